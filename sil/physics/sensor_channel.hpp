#pragma once
// The measurement chain every sensor shares: first-order lag on the truth, then sampling at the
// sensor's rate, bias, white noise, quantisation and scheduled dropouts. One random stream per
// channel, so adding a sensor does not change another's noise.

#include <cstdint>
#include <vector>

#include "physics/random.hpp"

namespace divepilot::sil {

struct DropoutWindow {
  double start_s;
  double end_s;  // no samples in [start, end)
};

struct SensorChannelConfig {
  bool enabled = true;
  double rate_hz = 50.0;
  double noise_sd = 0.0;   // white, in the quantity's unit
  double bias = 0.0;       // constant offset
  double quantum = 0.0;    // resolution (0: none); output is round(value/quantum)·quantum
  double lag_s = 0.0;      // first-order time constant on the truth (0: none)
  std::vector<DropoutWindow> dropouts;
  std::uint64_t seed = 0;
};

struct SensorReading {
  double value = 0.0;
  bool valid = false;  // false during dropouts, before the first sample, and on no-return
  bool fresh = false;  // a new sample was taken at this step
};

class SensorChannel {
 public:
  explicit SensorChannel(const SensorChannelConfig& c);

  // Called once per control step at time t with the truth; samples when t reaches the next
  // sample time. extra_offset is added with the bias (e.g. a gyro's random-walk bias).
  void update(double t_s, double dt_s, double truth, double extra_offset = 0.0) noexcept;
  // A sample with no return (echo sounder out of range): consumes the sample slot, invalid.
  void update_no_return(double t_s, double dt_s) noexcept;

  [[nodiscard]] const SensorReading& reading() const noexcept { return reading_; }
  [[nodiscard]] Random& random() noexcept { return rng_; }

 private:
  bool due(double t_s) noexcept;
  [[nodiscard]] bool in_dropout(double t_s) const noexcept;

  SensorChannelConfig c_;
  Random rng_;
  double lagged_ = 0.0;
  bool primed_ = false;
  double next_sample_s_ = 0.0;
  SensorReading reading_;
};

}  // namespace divepilot::sil
