#pragma once
// One cycle as the log sees it: a plain, trivially copyable record that the cycle pushes into the
// lock-free ring and the logging thread formats (app/csv_log.hpp). Numbers only: formatting mode
// and fault names is the logging thread's work, never the cycle's.

#include <array>
#include <cstddef>
#include <cstdint>

#include "app/spsc_ring.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::app {

struct CycleRecord {
  double time_s{0.0};  // slot start on the flight clock, seconds since the first slot
  std::uint32_t cycle{0};
  std::uint8_t mode{0};      // autopilot::Mode by value
  std::uint32_t faults{0};   // safety::FaultSet (cycle/fault_id.hpp)
  // Safety: what changed this cycle, by value (the logging thread names them and writes the
  // human-readable lines from these; see app/event_log.hpp).
  bool degraded{false};
  std::uint8_t previous_mode{0};     // != mode: the mode changed this cycle
  std::uint8_t cause{0};             // autopilot::TransitionCause
  std::uint8_t cause_fault{static_cast<std::uint8_t>(safety::FaultId::count)};  // when cause = fault
  std::uint8_t rejected{0};          // autopilot::RejectReason of this cycle's refused request
  std::uint8_t rejected_request{0};  // autopilot::ModeRequest
  std::uint8_t mission_leg{0};
  std::uint32_t faults_raised{0};
  std::uint32_t faults_cleared{0};
  std::array<std::uint16_t, safety::kFaultCount> times_raised{};  // per fault, so far (EMCY count)
  double max_depth_limit_m{0.0};
  double depth_rate_m_s{0.0};
  std::uint8_t bus_state{0}; // hal::BusState by value
  bool overrun{false};       // this cycle started late or finished after its slot
  std::uint8_t missed_frames{0};  // devices that did not answer this cycle's SYNC by the deadline
  std::uint32_t missing_mask{0};  // which ones (bit per AutopilotDevices::Device)
  // Inputs (as handed to the core).
  double pressure_pa{0.0};
  double pitch_in_rad{0.0};
  double pitch_rate_rad_s{0.0};
  double plane_feedback_rad{0.0};
  double rpm_feedback{0.0};
  double echo_down_m{0.0};
  double echo_ahead_m{0.0};
  double speed_log_m_s{0.0};
  // Outputs of the core.
  double depth_m{0.0};
  double pitch_rad{0.0};
  double altitude_m{0.0};
  double speed_m_s{0.0};
  std::uint8_t speed_source{0};  // autopilot::SpeedSource by value
  double speed_setpoint_m_s{0.0};
  double depth_setpoint_m{0.0};
  double depth_reference_m{0.0};
  double plane_cmd_rad{0.0};
  double rpm_cmd{0.0};
  double est_pitch_rate_rad_s{0.0};
  double est_pitch_rad{0.0};
  double est_depth_m{0.0};
  double law_diagnostic{0.0};
  double plane_expected_rad{0.0};
  double thruster_expected_rpm{0.0};
  // Timing: how late the cycle woke and how long it took to its last frame (flight clock; both 0
  // in lockstep, where the clock stands still inside a cycle).
  double late_us{0.0};
  double busy_us{0.0};
  std::uint64_t log_drops{0};  // records lost so far because the ring was full (before this one)
};

// 4096 records: 82 s at 50 Hz, far more than the logging thread's 10 ms polling needs.
inline constexpr std::size_t kLogRingCapacity = 4096;
using LogRing = SpscRing<CycleRecord, kLogRingCapacity>;

}  // namespace divepilot::app
