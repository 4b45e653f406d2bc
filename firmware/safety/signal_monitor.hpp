#pragma once
// Plausibility checks of one measured signal, evaluated once per cycle on the latest value the
// driver accepted (CRC, counter and range of the frame are the driver's; these are the physics):
//   stale        no accepted frame for longer than stale_after_s;
//   non_finite   NaN or infinite value;
//   out_of_range outside [min, max] of the physical quantity (not of the frame encoding);
//   rate         |change| between two fresh samples above max_rate_per_s * dt + rate_noise_allowance
//                (a 5 m depth jump in one 20 ms cycle is not water, it is a sensor; the allowance
//                keeps the sensor's own noise, many sigma of it, from tripping the check);
//   stuck        no change larger than stuck_epsilon for stuck_after_s while samples keep coming
//                (a live sensor with noise never repeats itself that long).
// Each check returns its own bit, so each becomes its own named fault.

#include <cstdint>

namespace divepilot::safety {

enum SignalCheck : std::uint8_t {
  kStale = 1U << 0U,
  kNonFinite = 1U << 1U,
  kOutOfRange = 1U << 2U,
  kRate = 1U << 3U,
  kStuck = 1U << 4U,
};

struct SignalLimits {
  double min{-1e300};
  double max{1e300};
  double max_rate_per_s{0.0};   // <= 0: not checked
  double rate_noise_allowance{0.0};  // same unit as the value
  double stale_after_s{0.2};
  double stuck_after_s{0.0};    // <= 0: not checked
  double stuck_epsilon{0.0};
};

class SignalMonitor {
 public:
  explicit SignalMonitor(const SignalLimits& limits) noexcept : limits_(limits) {}

  /// `value` and `stamp_s` are the driver's latest accepted sample and its receive time (a
  /// negative stamp: never received); `now_s` is the cycle time. Returns the failed checks.
  std::uint8_t evaluate(double value, double stamp_s, double now_s) noexcept;

  [[nodiscard]] const SignalLimits& limits() const noexcept { return limits_; }

 private:
  SignalLimits limits_;
  double last_stamp_s_{-1.0};
  double last_value_{0.0};
  bool have_last_{false};
  double unchanged_since_s_{0.0};
  double reference_value_{0.0};  // value at the start of the present unchanged run
};

}  // namespace divepilot::safety
