#include "app/emcy_scheduler.hpp"

#include <bit>
#include <limits>

namespace divepilot::app {
namespace {

constexpr safety::FaultSet kKnown =
    safety::kFaultCount >= 32 ? ~safety::FaultSet{0} : (safety::FaultSet{1} << safety::kFaultCount) - 1U;
constexpr std::uint8_t kResetFaultId = 0xFF;

}  // namespace

std::uint8_t error_register(safety::FaultSet active) noexcept {
  active &= kKnown;
  if (active == 0U) return 0;
  std::uint8_t reg = 0x01;
  for (std::size_t i = 0; i < safety::kFaultCount; ++i) {
    if ((active & (safety::FaultSet{1} << i)) == 0U) continue;
    const std::uint16_t code = safety::kFaultInfo[i].emcy_code;
    if ((code & 0xFF00U) == 0x8100U || (code & 0xFF00U) == 0x8200U) reg |= 0x10;
    if ((code & 0xFF00U) == 0xFF00U) reg |= 0x80;
  }
  return reg;
}

std::size_t EmcyScheduler::schedule(const autopilot::Outputs& outputs, Frames& out) noexcept {
  const safety::FaultSet raised = outputs.faults_raised & kKnown;
  coalesced_ += static_cast<std::uint64_t>(std::popcount(raised & pending_));
  for (std::size_t i = 0; i < safety::kFaultCount; ++i) {
    if ((raised & (safety::FaultSet{1} << i)) != 0U && counts_[i] < std::numeric_limits<std::uint16_t>::max()) {
      ++counts_[i];
    }
  }
  pending_ |= raised;

  std::size_t n = 0;
  while (n < kMaxPerCycle && pending_ != 0U) {
    const auto id = static_cast<unsigned>(std::countr_zero(pending_));
    const safety::FaultSet b = safety::FaultSet{1} << id;
    pending_ &= ~b;
    // The register says what is wrong now; a fault that cleared before its turn still counts in
    // its own frame, so a non-zero code never comes with an empty register.
    const std::uint16_t count = counts_[id];
    out[n++] = hal::AutopilotEmergency{{}, safety::kFaultInfo[id].emcy_code, error_register(outputs.faults | b),
                                       static_cast<std::uint8_t>(id),
                                       static_cast<std::uint8_t>(count > 255U ? 255U : count)};
    reset_owed_ = true;
    ++sent_;
  }
  if (pending_ != 0U) {
    ++deferred_cycles_;
  } else if (n < kMaxPerCycle && reset_owed_ && (outputs.faults & kKnown) == 0U) {
    out[n++] = hal::AutopilotEmergency{{}, 0x0000, 0x00, kResetFaultId, 0};
    reset_owed_ = false;
    ++resets_;
  }
  return n;
}

}  // namespace divepilot::app
