#pragma once
// Magnitude limits and the boundary-layer switching function of sliding-mode control.

namespace divepilot::core {

/// x clipped to [lo, hi]. A NaN input returns lo: a limiter must never pass a NaN to an actuator.
[[nodiscard]] double clamp(double x, double lo, double hi) noexcept;

/// x clipped to [-limit, limit] (limit >= 0).
[[nodiscard]] double saturate(double x, double limit) noexcept;

/// Boundary-layer sign (Cristi et al. 1990, eq. 42): +1 above phi, -1 below -phi, sigma/phi
/// inside. phi <= 0 degenerates to the plain sign function (0 at sigma == 0).
[[nodiscard]] double satsgn(double sigma, double phi) noexcept;

}  // namespace divepilot::core
