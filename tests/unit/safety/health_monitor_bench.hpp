#pragma once
// A synthetic 50 Hz Inputs stream for the health-monitor tests: every device answers every
// cycle (stamp = cycle time), heartbeats once a second (cycles k % 50 == 0), the mission
// computer at 10 Hz (k % 5 == 0). A test changes the truth or switches a device off between
// steps. With `dither` on, depth and attitude alternate by 0.5 mm / 1e-4 rad so that a test
// longer than the 10 s stuck time does not see a (correctly) stuck sensor.

#include <array>
#include <cmath>

#include "cycle/autopilot_io.hpp"
#include "safety/health_monitor.hpp"

namespace divepilot::safety::test {

inline constexpr double kPeriod = 0.02;
inline constexpr double kRho = 1025.0;
inline constexpr double kGravity = 9.80665;
inline constexpr double kSurfacePa = 101325.0;

// Bench::until's `raised` argument.
inline constexpr bool kRaised = true;
inline constexpr bool kCleared = false;

inline double t_of(int cycle) { return cycle * kPeriod; }
inline double pressure_at(double depth_m) { return kSurfacePa + kRho * kGravity * depth_m; }

struct Bench {
  HealthConfig cfg{HealthMonitor::default_config()};
  HealthMonitor hm;
  autopilot::Inputs in{};
  CoreObservations obs{};
  int k{0};                   // the next cycle to run
  FaultSet ever_raised{0};    // every fault raised so far

  // What the devices report.
  double depth_m{10.0};
  double pitch_rad{0.0};
  double q_rad_s{0.0};
  double plane_rad{0.0};
  double rpm{1500.0};
  double range_down_m{20.0};
  double range_ahead_m{23.094};  // the same flat seabed on the 30 deg beam: 20 / cos 30 deg
  double quality_down{100.0};
  double quality_ahead{100.0};
  double speed_m_s{1.5};      // the speed log's (dithered by 1 mm/s like the others)
  bool dither{true};
  bool pressure_on{true};
  bool attitude_on{true};
  bool servo_on{true};
  bool thruster_on{true};
  bool echo_on{true};
  bool speed_log_on{true};
  bool speed_dither{true};    // off: the log repeats its value exactly (stuck)
  bool mission_on{true};
  std::array<bool, autopilot::kNodeSlots> heartbeat_on{true, true, true, true, true, true, true, true};
  std::array<std::uint8_t, autopilot::kNodeSlots> nmt{5, 5, 5, 5, 5, 5, 5, 5};

  Bench() {
    obs.plane_expected_rad = 0.0;
    obs.thruster_expected_rpm = 1500.0;
  }
  void start() { hm.init(cfg, kRho, kSurfacePa, kGravity); }

  const HealthReport& step() {
    const double t = t_of(k);
    in.time_s = t;
    in.cycle = static_cast<std::uint32_t>(k);
    const double d = (dither && (k & 1) != 0) ? 1.0 : 0.0;
    if (pressure_on) {
      in.pressure.pressure_pa = pressure_at(depth_m + 0.0005 * d);
      in.pressure.stamp_s = t;
    }
    if (attitude_on) {
      in.attitude.pitch_rad = pitch_rad + 1e-4 * d;
      in.attitude.pitch_rate_rad_s = q_rad_s + 1e-4 * d;
      in.attitude.stamp_s = t;
    }
    if (servo_on) {
      in.servo.angle_rad = plane_rad;
      in.servo.stamp_s = t;
    }
    if (thruster_on) {
      in.thruster.speed_rpm = rpm;
      in.thruster.stamp_s = t;
    }
    if (echo_on) {
      in.echo_down = {range_down_m, quality_down, t};
      in.echo_ahead = {range_ahead_m, quality_ahead, t};
    }
    if (speed_log_on) in.speed_log = {speed_m_s + (speed_dither ? 0.001 * d : 0.0), t};
    if (mission_on && k % 5 == 0) in.setpoint.stamp_s = t;
    for (std::size_t i = 0; i < autopilot::kNodeSlots; ++i) {
      if (heartbeat_on[i] && k % 50 == 0) {
        in.nodes[i].heartbeat_stamp_s = t;
        in.nodes[i].nmt_state = nmt[i];
      }
    }
    ++k;
    const HealthReport& r = hm.update(in, obs);
    ever_raised |= r.raised;
    return r;
  }

  /// Runs cycles until `k == cycle` (cycle itself not run).
  void run_to(int cycle) {
    while (k < cycle) step();
  }

  /// Steps, calling each(*this) before every cycle, until `f` is raised (or cleared, when
  /// `raised` is false); returns that cycle, or -1 after `limit` cycles.
  template <class Each>
  int until(FaultId f, bool raised, int limit, Each each) {
    for (int i = 0; i < limit; ++i) {
      each(*this);
      const HealthReport& r = step();
      if (has(raised ? r.raised : r.cleared, f)) return k - 1;
    }
    return -1;
  }
  int until(FaultId f, bool raised, int limit) {
    return until(f, raised, limit, [](Bench&) {});
  }

  [[nodiscard]] const FaultLatch& latch(FaultId f) const { return hm.latch(f); }
  [[nodiscard]] const HealthReport& report() const { return hm.report(); }
};

/// The latch's record after exactly one raise, on `cycle`.
#define CHECK_RAISED_ONCE(bench, fault, cycle)                                           \
  do {                                                                                   \
    LONGS_EQUAL(1, (bench).latch(fault).times_raised());                                 \
    DOUBLES_EQUAL(::divepilot::safety::test::t_of(cycle), (bench).latch(fault).first_raised_s(), 1e-9); \
  } while (false)

}  // namespace divepilot::safety::test
