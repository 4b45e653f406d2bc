#include "control/nmp/integral_smc_law.hpp"

namespace divepilot::control {

void IntegralSmcLaw::read(LawSection& s, Params& p) noexcept {
  s.numbers("poles_per_s", p.depth.poles.data(), 3, kRealPoleMin, kRealPoleMax, kRealPoles);
  s.number("k1_per_s", p.depth.k1_per_s, 1e-3, 100.0, "0.001 .. 100 1/s");
  s.number("k2_m_s3", p.depth.k2_m_s3, 0.0, 100.0, "0 .. 100 m/s^3");
  s.number("epsilon_m_s2", p.depth.epsilon_m_s2, 1e-6, 100.0, "1e-6 .. 100 m/s^2");
  read_redefined_output_common(s, p.pitch, p.offset_feedforward, p.plane_filter_s);
}

core::DesignStatus IntegralSmcLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  return make_redefined_output_law(ctx, p, out);
}

}  // namespace divepilot::control
