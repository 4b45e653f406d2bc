#include "control/nmp/depth_normal_form.hpp"

#include <cmath>

namespace divepilot::control {

core::DesignStatus DepthNormalForm::init(const model::HeavePitchModel& m) noexcept {
  DepthNormalForm d;
  if (const auto st = redefine_depth_output(m, d.r_); !st.ok()) return st;
  d.ca_ = d.r_.c * m.a;
  d.ca2_ = d.ca_ * m.a;
  d.ca3_ = d.ca2_ * m.a;
  d.b_star_ = (d.ca2_ * m.b)(0);
  // Relative degree 3 means C b = C A b = 0 (the redefinition makes them so) and C A² b != 0.
  if (!(std::fabs(d.b_star_) > 1e-9)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "the redefined output has C A^2 b = 0");
  }
  *this = d;
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
