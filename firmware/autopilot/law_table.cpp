// The factories of law_table.hpp: each designs its law from the configuration at init.
#include "autopilot/law_table.hpp"

#include <cmath>

#include "autopilot/autopilot_config.hpp"
#include "autopilot/control_law.hpp"
#include "control/smc/sliding_mode_design.hpp"

namespace divepilot::autopilot {

core::DesignStatus make_smc(const AutopilotConfig& config, ControlLaw& law) noexcept {
  control::SlidingModeDesign sd;
  if (auto st = control::design_sliding_mode(config.model, config.smc_poles, sd); !st.ok()) return st;
  law.emplace<control::SlidingModeController>(sd, config.smc);
  return core::DesignStatus::success();
}

core::DesignStatus make_adaptive_smc(const AutopilotConfig& config, ControlLaw& law) noexcept {
  control::AdaptiveSmcDesign ad;
  if (auto st = control::design_adaptive_smc(config.model, config.adaptive_poles, ad); !st.ok()) return st;
  law.emplace<control::AdaptiveSlidingModeController>(ad, config.adaptive, config.cycle_period_s);
  return core::DesignStatus::success();
}

core::DesignStatus make_self_tuning_smc(const AutopilotConfig& config, ControlLaw& law) noexcept {
  control::SlidingModeDesign sd;
  if (auto st = control::design_sliding_mode(config.model, config.smc_poles, sd); !st.ok()) return st;
  law.emplace<control::SelfTuningSmc>(sd, config.smc, config.identification);
  return core::DesignStatus::success();
}

// The plane limit is the autopilot's one (smc.plane_limit_rad), the pitch set point limit the
// guidance's, never beyond the envelope's.
core::DesignStatus make_pid_cascade(const AutopilotConfig& config, ControlLaw& law) noexcept {
  control::PidCascadeGains g = config.pid_cascade;
  g.plane_limit_rad = config.smc.plane_limit_rad;
  g.max_pitch_rad = std::fmin(config.guidance.max_pitch_rad, config.envelope.max_pitch_rad);
  if (!(config.cycle_period_s > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "cycle period must be > 0");
  }
  law.emplace<control::PidCascade>(g, config.model.b, config.cycle_period_s);
  return core::DesignStatus::success();
}

}  // namespace divepilot::autopilot
