#include "app/event_log.hpp"

#include "cycle/mode.hpp"
#include "cycle/transition.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::app {
namespace {

const char* mode_name(std::uint8_t m) { return autopilot::to_string(static_cast<autopilot::Mode>(m)); }

}  // namespace

void write_event_lines(std::FILE* out, const CycleRecord& r) {
  for (std::size_t i = 0; i < safety::kFaultCount; ++i) {
    if ((r.faults_raised & (1U << i)) == 0U) continue;
    std::fprintf(out, "divepilot: t=%.2f s fault raised: %s (count %u)\n", r.time_s, safety::kFaultInfo[i].name,
                 static_cast<unsigned>(r.times_raised[i]));
  }
  if (r.mode != r.previous_mode) {
    const auto cause = static_cast<autopilot::TransitionCause>(r.cause);
    if (cause == autopilot::TransitionCause::fault && r.cause_fault < safety::kFaultCount) {
      std::fprintf(out, "divepilot: t=%.2f s mode %s -> %s (fault %s)\n", r.time_s, mode_name(r.previous_mode),
                   mode_name(r.mode), safety::kFaultInfo[r.cause_fault].name);
    } else {
      std::fprintf(out, "divepilot: t=%.2f s mode %s -> %s (%s)\n", r.time_s, mode_name(r.previous_mode),
                   mode_name(r.mode), autopilot::to_string(cause));
    }
  }
  for (std::size_t i = 0; i < safety::kFaultCount; ++i) {
    if ((r.faults_cleared & (1U << i)) == 0U) continue;
    std::fprintf(out, "divepilot: t=%.2f s fault cleared: %s (count %u)\n", r.time_s, safety::kFaultInfo[i].name,
                 static_cast<unsigned>(r.times_raised[i]));
  }
  if (r.rejected != static_cast<std::uint8_t>(autopilot::RejectReason::none)) {
    std::fprintf(out, "divepilot: t=%.2f s request %s rejected: %s (mode %s)\n", r.time_s,
                 autopilot::to_string(static_cast<autopilot::ModeRequest>(r.rejected_request)),
                 autopilot::to_string(static_cast<autopilot::RejectReason>(r.rejected)), mode_name(r.mode));
  }
}

}  // namespace divepilot::app
