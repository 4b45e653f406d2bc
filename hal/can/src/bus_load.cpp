#include "divepilot/hal/can/bus_load.hpp"

#include "divepilot/hal/can/message_set.hpp"

namespace divepilot::hal::can {

BusLoad message_set_bus_load(double bitrate_bps, double cycle_hz) noexcept {
  BusLoad load{};
  for (const MessageDefinition* m : kMessageSet) {
    const double fps = frames_per_second(m->rate, cycle_hz);
    load.frames_per_second += fps;
    load.bits_per_second += fps * worst_case_frame_bits(m->dlc);
  }
  load.utilisation = bitrate_bps > 0.0 ? load.bits_per_second / bitrate_bps : 0.0;
  return load;
}

}  // namespace divepilot::hal::can
