#pragma once
// The frequency of the sinusoid a vehicle meets, measured on line (issue 15, beyond the thesis: its
// servocompensator is designed for a known ω0). The signal (the plane flown: it moves at the
// encounter frequency whether or not the servocompensator is on, where the depth stops moving once
// it is) is band-passed: a first-order high-pass (`highpass_s`, removing the trim and slow
// manoeuvres) and a first-order low-pass (`lowpass_s`, removing the sensors' noise the plane
// carries; exact ZOH). Its upward zero crossings, with a hysteresis of a third of its
// amplitude so noise cannot add crossings, give periods, and the mean of the last `periods` gives
// ω = 2π / mean. Whole periods, not half ones: a residual offset makes the half periods alternate
// long and short (measured on the SIL's plane in chockalingam-waves-10m.toml: 4.2 / 5.6 s, 3.1 /
// 6.9 s, ... for a 9.56 s period), their sum does not. The estimate is valid while the amplitude
// (√2 × the rms, exponentially weighted over `rms_s`) is at least `min_amplitude` (half that once
// valid: hysteresis), ω lies in [min, max], the last crossing is not overdue and, to come on, the
// last `periods` agree within ±25 % of their mean (a step or a manoeuvre gives a few irregular
// crossings, not a sinusoid). Once on, ω is the mean of the last kMaxPeriods periods that agree
// with it: a finer estimate (on the SIL's plane single periods scatter by ±0.6 s of 9.56 s), and
// one odd period does not switch the servocompensator off. Allocation-free, bounded time per step.

#include <array>

#include "core/design_status.hpp"

namespace divepilot::control {

struct WaveFrequencyParams {
  double min_rad_s{0.3};        // the band searched (REMUS 100 in head and following seas of
  double max_rad_s{1.5};        // 4-20 s periods)
  double min_amplitude{0.01};   // of the signal (rad for the plane)
  double highpass_s{20.0};      // the band-pass's time constants
  double lowpass_s{0.5};
  double rms_s{30.0};           // the amplitude's averaging time constant
  int periods{6};               // periods that must agree to come on (at most kMaxPeriods; once on,
                                // every stored one that agrees is averaged)
};

class WaveFrequencyEstimator {
 public:
  static constexpr int kMaxPeriods = 16;

  [[nodiscard]] core::DesignStatus init(const WaveFrequencyParams& p, double period_s) noexcept;
  /// One sample per cycle; a non-finite one is skipped (the time still runs).
  void update(double signal) noexcept;
  void reset() noexcept;

  [[nodiscard]] bool valid() const noexcept { return valid_; }
  /// rad/s; the last valid estimate (0 before the first).
  [[nodiscard]] double omega() const noexcept { return omega_; }
  [[nodiscard]] double amplitude() const noexcept { return amplitude_; }

 private:
  struct Mean {
    double s{0.0};
    bool agree{true};
  };
  [[nodiscard]] Mean last(int n) const noexcept;
  void judge() noexcept;

  WaveFrequencyParams p_{};
  double dt_{0.02};
  double hp_a_{1.0};      // high-pass pole e^(-T/τ)
  double lp_c_{1.0};      // low-pass step weight 1 - e^(-T/τ)
  double ms_b_{0.0};      // mean-square step weight 1 - e^(-T/rms_s)
  double x_prev_{0.0};
  double y_{0.0};         // high-passed
  double z_{0.0};         // and low-passed
  double ms_{0.0};
  double amplitude_{0.0};
  bool primed_{false};
  int side_{0};           // +1 above +h, -1 below -h, 0 not yet known
  double since_s_{0.0};   // time since the last upward crossing
  bool crossed_once_{false};
  std::array<double, kMaxPeriods> periods_{};
  int count_{0};          // periods stored (at most kMaxPeriods, a ring)
  int next_{0};
  double omega_{0.0};
  bool valid_{false};
};

}  // namespace divepilot::control
