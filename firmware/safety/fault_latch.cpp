#include "safety/fault_latch.hpp"

#include <cmath>

namespace divepilot::safety {

FaultLatch::FaultLatch(std::uint16_t raise_after, std::uint16_t clear_after) noexcept
    : raise_after_(raise_after == 0 ? std::uint16_t{1} : raise_after),
      clear_after_(clear_after == 0 ? std::uint16_t{1} : clear_after) {}

FaultLatch::Change FaultLatch::update(bool bad, double time_s) noexcept {
  if (bad) ++bad_cycles_;
  if (bad == active_) {
    run_ = 0;
    return Change::none;
  }
  ++run_;
  if (run_ < (active_ ? clear_after_ : raise_after_)) return Change::none;
  run_ = 0;
  active_ = bad;
  last_change_s_ = time_s;
  if (!active_) return Change::cleared;
  ++raised_;
  if (std::isnan(first_raised_s_)) first_raised_s_ = time_s;
  return Change::raised;
}

}  // namespace divepilot::safety
