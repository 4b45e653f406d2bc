#pragma once
// Self-tuning sliding-mode control: RLS identification of the pitch-rate ARX model (Cristi1990,
// eq. 3) every cycle and on-line re-design of the SMC (sec. III) from the identified model when
// the estimate is trusted. Fixed-size, allocation-free, bounded time per step (one RLS update,
// one 2x2 root/log conversion, one 3x3 pole placement and one cofactor null vector).
//
// Trust (all must hold in the cycle):
//   1. at least `min_samples` updates since start;
//   2. persistence of excitation (core::Rls: lambda_min of the mean information > threshold);
//   3. residual: the exponentially weighted mean square of the a-priori prediction error is
//      below `residual_ms_max` (a model that does not predict q is not used);
//   4. plausibility: the ARX model converts to a continuous one, and its (a1, a2, b) lie in the
//      configured box (which also fixes the sign of b);
//   5. the re-design with the configured poles succeeds.
// Otherwise the last good design stays in the controller.

#include "control/law_input.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "core/poles.hpp"
#include "core/rls.hpp"
#include "model/arx_model.hpp"

namespace divepilot::control {

struct SelfTuningConfig {
  double period_s{0.02};              // cycle period
  // The ARX model is sampled every `decimation` cycles (T_id = decimation * period_s) with the
  // plane angle averaged over each interval (its best ZOH approximation). At 50 Hz the pitch
  // dynamics (poles -0.05 and -0.65 1/s) put both ARX poles within 1.3 % of z = 1 and make
  // q(k-1), q(k-2) nearly collinear, so gyro noise of 2e-5 rad/s already biases a2 by >100 %;
  // at T_id = 0.2 s the same data gives < 1 % (tests/unit/control/identification_test.cpp).
  int decimation{25};
  // After `iv_start_samples` least-squares updates, switch to instrumental variables with the
  // auxiliary-model instruments zeta = [q_aux(j-1), q_aux(j-2), delta(j-1), delta(j-2)], q_aux
  // simulated from the plane angle by the current estimate (Young's IV; Ljung sec. 7.6). Plain LS
  // on pitch rate with 1e-4 rad/s gyro noise biases a2 by >100 %; IV removes the bias.
  bool instrumental_variables{true};
  int iv_start_samples{100};
  double aux_limit{10.0};  // rad/s
  core::RlsConfig<4> rls{};           // theta = [a1, a2, b1, b2]; bounds = plausible ARX set
  model::ArxModel initial{};          // RLS start (usually the ZOH equivalent of the nominal model)
  int min_samples{500};
  double residual_forgetting{0.99};
  double residual_ms_max{1e-6};       // (rad/s)^2
  model::DivePlaneModel continuous_lower{0.05, -1.0, -1.0, 0.0};   // u0 ignored
  model::DivePlaneModel continuous_upper{5.0, 1.0, -1e-4, 0.0};
  core::Poles<3> poles{0.0, -0.25, -0.27};
  double u0{6.0};
};

class SelfTuningSmc {
 public:
  SelfTuningSmc(const SlidingModeDesign& initial_design, const SlidingModeGains& gains,
                const SelfTuningConfig& config) noexcept;

  /// x = state error for the law; q_measured = this cycle's pitch rate (the identification
  /// output); previous_delta = the plane angle applied over the last cycle (actuator model).
  double step(const model::StateVector& x, double q_measured, double previous_delta) noexcept;

  // The common law interface (control/law_input.hpp): the measured pitch rate is the
  // identification's output. The identification is kept across a mode change or a handover.
  double step(const LawInput& in) noexcept {
    return step(in.error, in.measured(model::kPitchRate), in.previous_plane_rad);
  }
  void reset(const LawInput&, double) noexcept {}
  [[nodiscard]] double diagnostic() const noexcept { return smc_.sigma(); }  // the surface sigma

  /// Verdict of the last identification instant (true: the SMC was re-designed then).
  [[nodiscard]] bool trusted() const noexcept { return trusted_; }
  [[nodiscard]] int redesigns() const noexcept { return redesigns_; }
  [[nodiscard]] const core::Rls<4>& rls() const noexcept { return rls_; }
  [[nodiscard]] const model::DivePlaneModel& identified() const noexcept { return identified_; }
  [[nodiscard]] double residual_ms() const noexcept { return residual_ms_; }
  [[nodiscard]] const SlidingModeController& controller() const noexcept { return smc_; }
  [[nodiscard]] double identification_period() const noexcept { return cfg_.period_s * cfg_.decimation; }

  /// Identification only (no trust test, no re-design): open-loop identification runs and tests.
  void identify(double q_measured, double previous_delta) noexcept;

 private:
  void try_redesign() noexcept;

  SelfTuningConfig cfg_;
  SlidingModeController smc_;
  core::Rls<4> rls_;
  model::DivePlaneModel identified_{};
  double q1_{0.0}, q2_{0.0}, d1_{0.0}, d2_{0.0};
  double delta_sum_{0.0};
  double qa1_{0.0}, qa2_{0.0};  // auxiliary-model outputs
  int phase_{0};
  bool fresh_{false};
  int samples_{0};
  int history_{0};
  double residual_ms_{0.0};
  bool trusted_{false};
  int redesigns_{0};
};

}  // namespace divepilot::control
