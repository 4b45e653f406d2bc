#include "app/csv_log.hpp"

#include <array>
#include <cinttypes>

#include "cycle/autopilot_io.hpp"
#include "cycle/mode.hpp"
#include "cycle/transition.hpp"
#include "divepilot/hal/can_port.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::app {
namespace {

void real(std::FILE* f, double v) { std::fprintf(f, "%.10g", v); }
void integer(std::FILE* f, std::uint64_t v) { std::fprintf(f, "%" PRIu64, v); }

void mode_name(std::FILE* f, std::uint8_t m) {
  std::fputs(autopilot::to_string(static_cast<autopilot::Mode>(m)), f);
}

void fault_names(std::FILE* f, std::uint32_t bits) {
  bool first = true;
  for (unsigned i = 0; i < 32U; ++i) {
    if ((bits & (1U << i)) == 0U) continue;
    if (!first) std::fputc('|', f);
    first = false;
    if (i < safety::kFaultCount) {
      std::fputs(safety::kFaultInfo[i].name, f);
    } else {
      std::fprintf(f, "bit%u", i);
    }
  }
}

void fault_name(std::FILE* f, std::uint8_t id) {
  if (id < safety::kFaultCount) std::fputs(safety::kFaultInfo[id].name, f);  // empty cell: none
}

struct Column {
  const char* name;
  void (*write)(std::FILE*, const CycleRecord&);
};

// The first twelve are run_directory.py's required columns, in its order.
constexpr std::array kColumns{
    Column{"time_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.time_s); }},
    Column{"cycle", [](std::FILE* f, const CycleRecord& r) { integer(f, r.cycle); }},
    Column{"mode", [](std::FILE* f, const CycleRecord& r) { mode_name(f, r.mode); }},
    Column{"faults", [](std::FILE* f, const CycleRecord& r) { fault_names(f, r.faults); }},
    Column{"depth_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.depth_m); }},
    Column{"pitch_rad", [](std::FILE* f, const CycleRecord& r) { real(f, r.pitch_rad); }},
    Column{"pitch_rate_rad_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.pitch_rate_rad_s); }},
    Column{"depth_setpoint_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.depth_setpoint_m); }},
    Column{"plane_cmd_rad", [](std::FILE* f, const CycleRecord& r) { real(f, r.plane_cmd_rad); }},
    Column{"rpm_cmd", [](std::FILE* f, const CycleRecord& r) { real(f, r.rpm_cmd); }},
    Column{"overrun", [](std::FILE* f, const CycleRecord& r) { integer(f, r.overrun ? 1U : 0U); }},
    Column{"missed_frames", [](std::FILE* f, const CycleRecord& r) { integer(f, r.missed_frames); }},
    // Estimates and actuator models.
    Column{"est_pitch_rate_rad_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.est_pitch_rate_rad_s); }},
    Column{"est_pitch_rad", [](std::FILE* f, const CycleRecord& r) { real(f, r.est_pitch_rad); }},
    Column{"est_depth_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.est_depth_m); }},
    Column{"depth_reference_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.depth_reference_m); }},
    Column{"law_diagnostic", [](std::FILE* f, const CycleRecord& r) { real(f, r.law_diagnostic); }},
    Column{"plane_expected_rad", [](std::FILE* f, const CycleRecord& r) { real(f, r.plane_expected_rad); }},
    Column{"plane_feedback_rad", [](std::FILE* f, const CycleRecord& r) { real(f, r.plane_feedback_rad); }},
    Column{"rpm_feedback", [](std::FILE* f, const CycleRecord& r) { real(f, r.rpm_feedback); }},
    Column{"thruster_expected_rpm", [](std::FILE* f, const CycleRecord& r) { real(f, r.thruster_expected_rpm); }},
    Column{"log_drops", [](std::FILE* f, const CycleRecord& r) { integer(f, r.log_drops); }},
    // Raw inputs and bus.
    Column{"pressure_pa", [](std::FILE* f, const CycleRecord& r) { real(f, r.pressure_pa); }},
    Column{"pitch_in_rad", [](std::FILE* f, const CycleRecord& r) { real(f, r.pitch_in_rad); }},
    Column{"echo_down_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.echo_down_m); }},
    Column{"echo_ahead_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.echo_ahead_m); }},
    Column{"altitude_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.altitude_m); }},
    Column{"missing_mask", [](std::FILE* f, const CycleRecord& r) { integer(f, r.missing_mask); }},
    Column{"bus_state", [](std::FILE* f, const CycleRecord& r) {
             std::fputs(hal::to_string(static_cast<hal::BusState>(r.bus_state)), f);
           }},
    Column{"late_us", [](std::FILE* f, const CycleRecord& r) { real(f, r.late_us); }},
    Column{"busy_us", [](std::FILE* f, const CycleRecord& r) { real(f, r.busy_us); }},
    // Safety columns, after all the older ones: names, not numbers. previous_mode/cause/cause_fault/rejected are this
    // cycle's: a mode change is a row whose previous_mode differs from its mode (row 0 included,
    // which has no row before it); cause is none on the cycles where nothing changed.
    Column{"degraded", [](std::FILE* f, const CycleRecord& r) { integer(f, r.degraded ? 1U : 0U); }},
    Column{"previous_mode", [](std::FILE* f, const CycleRecord& r) { mode_name(f, r.previous_mode); }},
    Column{"cause", [](std::FILE* f, const CycleRecord& r) {
             std::fputs(autopilot::to_string(static_cast<autopilot::TransitionCause>(r.cause)), f);
           }},
    Column{"cause_fault", [](std::FILE* f, const CycleRecord& r) { fault_name(f, r.cause_fault); }},
    Column{"rejected", [](std::FILE* f, const CycleRecord& r) {
             std::fputs(autopilot::to_string(static_cast<autopilot::RejectReason>(r.rejected)), f);
           }},
    Column{"rejected_request", [](std::FILE* f, const CycleRecord& r) {
             std::fputs(autopilot::to_string(static_cast<autopilot::ModeRequest>(r.rejected_request)), f);
           }},
    Column{"mission_leg", [](std::FILE* f, const CycleRecord& r) { integer(f, r.mission_leg); }},
    Column{"max_depth_limit_m", [](std::FILE* f, const CycleRecord& r) { real(f, r.max_depth_limit_m); }},
    Column{"depth_rate_m_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.depth_rate_m_s); }},
    // Speed through the water: the log's raw value, and what the cycle used with its source.
    Column{"speed_log_m_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.speed_log_m_s); }},
    Column{"speed_m_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.speed_m_s); }},
    Column{"speed_source", [](std::FILE* f, const CycleRecord& r) {
             std::fputs(autopilot::to_string(static_cast<autopilot::SpeedSource>(r.speed_source)), f);
           }},
    Column{"speed_setpoint_m_s", [](std::FILE* f, const CycleRecord& r) { real(f, r.speed_setpoint_m_s); }},
};

}  // namespace

std::string csv_header() {
  std::string h;
  for (const Column& c : kColumns) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

void write_csv_row(std::FILE* out, const CycleRecord& r) {
  bool first = true;
  for (const Column& c : kColumns) {
    if (!first) std::fputc(',', out);
    first = false;
    c.write(out, r);
  }
  std::fputc('\n', out);
}

}  // namespace divepilot::app
