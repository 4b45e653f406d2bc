#pragma once
// Second-order ARX model of pitch rate (Cristi1990, eq. 3 and Table I) and its conversions to and
// from the continuous design model.
//
//   q(k) = a1 q(k-1) + a2 q(k-2) + b1 delta(k-1) + b2 delta(k-2)
//
// Continuous -> ARX is the exact zero-order-hold equivalent of q/delta = b s / (s^2 + a1c s + a2c):
//   G(z) = (1 - z^-1) Z{ b / ((s - s1)(s - s2)) } = K (z - 1) / ((z - p1)(z - p2)),
//   p_i = e^(s_i T),  K = b (p1 - p2) / (s1 - s2),
// so a1 = p1 + p2, a2 = -p1 p2, b1 = K, b2 = -K (derivation: partial fractions of G(s)/s).
//
// ARX -> continuous (the mapping used for on-line design):
//   poles: s_i = ln(p_i) / T (principal branch; a complex pair gives a conjugate pair),
//          a1c = -(s1 + s2), a2c = s1 s2;
//   gain:  the continuous model has a zero at s = 0 (pitch rate of a constant plane angle decays),
//          so its low-frequency response is the slope (b / a2c) j w. The part of B(z) = b1 z + b2
//          that has this structure is K (z - 1) with K = (b1 - b2) / 2 (least-squares projection
//          of (b1, b2) onto b2 = -b1); b = K (s1 - s2) / (p1 - p2) inverts the ZOH map exactly and
//          matches the low-frequency slope K T / A(1) to O((sT)^2). The remainder b1 + b2 (a DC
//          pitch-rate gain the design model cannot represent) is reported, not used.

#include <complex>

#include "core/design_status.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::model {

struct ArxModel {
  double a1{0.0};
  double a2{0.0};
  double b1{0.0};
  double b2{0.0};
};

struct ArxPoles {
  std::complex<double> p1;
  std::complex<double> p2;  // conjugate of p1 when complex
  bool complex_pair{false};
};

/// Roots of z^2 - a1 z - a2 (p1 has the larger real part, or the positive imaginary part).
[[nodiscard]] ArxPoles arx_poles(const ArxModel& m) noexcept;

/// Zero of B(z) = b1 z + b2, i.e. -b2/b1 (NaN when b1 == 0: the zero is at infinity).
[[nodiscard]] double arx_zero(const ArxModel& m) noexcept;

struct ContinuousFromArx {
  DivePlaneModel model;       // a1, a2, b; u0 copied from the argument
  std::complex<double> s1;    // continuous poles
  std::complex<double> s2;
  double structural_residual{0.0};  // b1 + b2
};

/// Requires T > 0 and poles off the closed negative real axis (no continuous equivalent there).
[[nodiscard]] core::DesignStatus arx_to_continuous(const ArxModel& m, double period_s, double u0,
                                                   ContinuousFromArx& out) noexcept;

/// Exact ZOH equivalent of the continuous model's pitch-rate channel.
[[nodiscard]] core::DesignStatus continuous_to_arx(const DivePlaneModel& m, double period_s,
                                                   ArxModel& out) noexcept;

}  // namespace divepilot::model
