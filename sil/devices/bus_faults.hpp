#pragma once
// The bus-level faults of a scenario (every [[fault]] kind but the physical servo_jam, servo_slow
// and thruster_loss, which act in the Simulation) as BusDevices applies them:
//   values:   stuck_value, bias_step, noise_burst change what a device puts in its frame;
//   frames:   sensor_dropout, node_silence, bus_off, mission_silence stop a node's frames and/or
//             heartbeat; bus_off also makes the node deaf (an actuator then holds its last set
//             point); nan_payload writes the raw "not a number" pattern into one signal; bad_crc
//             corrupts the CRC byte;
//   events:   emcy and frame_flood add frames.
// Activity is evaluated at the time of the readings (t_k) by update(); see fault_schedule.hpp for
// the timing rule. Each fault has its own seeded random stream, drawn only while it acts, so a
// run is reproducible bit for bit and a fault does not shift another's draws. Allocation-free
// after construction.

#include <array>
#include <cstdint>
#include <vector>

#include "devices/emulated_devices.hpp"
#include "divepilot/hal/can/message_definition.hpp"
#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/device_data.hpp"
#include "physics/fault_schedule.hpp"
#include "physics/random.hpp"
#include "physics/scenario.hpp"

namespace divepilot::sil::devices {

// What the devices put in their frames this step: DeviceReadings, then the value faults.
struct DeviceValues {
  hal::PressureReading pressure{};
  hal::AttitudeReading attitude{};
  hal::SternServoFeedback servo{};
  hal::ThrusterFeedback thruster{};
  std::array<hal::EchoSounderReading, 2> echo{};  // [kEchoDown], [kEchoAhead]
  hal::SpeedLogReading speed_log{};
};

struct FaultCounters {
  std::uint32_t frames_suppressed{0};      // data frames a stopped node did not send
  std::uint32_t heartbeats_suppressed{0};
  std::uint32_t nan_frames{0};             // frames sent with the NaN pattern in a signal
  std::uint32_t crc_corrupted{0};          // frames sent with a wrong CRC-8 byte
  std::uint32_t crc_discarded{0};          // frames without a CRC-8, lost (see corrupt())
  std::uint32_t emcy_frames{0};
  std::uint64_t flood_frames{0};
};

class BusFaults {
 public:
  explicit BusFaults(const Scenario& scenario);

  // Which faults act at t_s (the time of the readings about to be sent).
  void update(double t_s) noexcept;
  // Stuck, bias and noise on this step's values, each clipped to its frame's range afterwards.
  void apply(DeviceValues& values) noexcept;

  [[nodiscard]] bool frames_stopped(Device d) const noexcept { return ((mute_ | dropout_) & bit(d)) != 0U; }
  [[nodiscard]] bool heartbeat_stopped(Device d) const noexcept { return ((mute_ | heartbeat_only_) & bit(d)) != 0U; }
  [[nodiscard]] bool deaf(Device d) const noexcept { return (deaf_ & bit(d)) != 0U; }

  // A data frame of `d` (message `m`) about to be sent: the NaN pattern into the faulted signal,
  // then, for bad_crc, the CRC byte corrupted. A frame whose message has no CRC-8 in hal's set
  // (every sensor frame today) cannot carry a bad application CRC: the corruption is then one the
  // bus's own CRC-15 catches, and the receiving controller discards the frame before software
  // sees it, so false is returned and the frame is not sent.
  [[nodiscard]] bool corrupt(Device d, const hal::can::MessageDefinition& m, hal::CanFrame& f) noexcept;

  // The EMCY and junk frames due in [t_s, t_s + dt_s), handed one by one to send(frame).
  template <typename Send>
  void event_frames(double t_s, double dt_s, Send&& send) noexcept {
    for (Entry& e : entries_) {
      if (e.spec.kind == FaultKind::emcy) {
        emcy_frames(e, t_s, send);
      } else if (e.spec.kind == FaultKind::frame_flood) {
        const std::int64_t due = flood_due(e, t_s + dt_s);
        for (; e.flood_sent < due; ++e.flood_sent) {
          send(flood_frame(e));
          ++counters_.flood_frames;
        }
      }
    }
  }

  void count_suppressed_frame() noexcept { ++counters_.frames_suppressed; }
  void count_suppressed_heartbeat() noexcept { ++counters_.heartbeats_suppressed; }
  [[nodiscard]] const FaultCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }
  // The CANopen EMCY frame of a node (CiA 301: error code, error register, 5 vendor bytes = 0).
  [[nodiscard]] static hal::CanFrame emcy_frame(Device d, std::uint16_t code, std::uint8_t error_register) noexcept;

 private:
  struct Entry {
    explicit Entry(const FaultSpec& s) : spec(s), rng(s.seed) {}
    FaultSpec spec;
    Random rng;
    bool active{false};
    bool capture{false};     // stuck_value: take the values at this activation
    DeviceValues held{};     // stuck_value: the values at start_s
    bool emcy_sent{false};
    bool reset_sent{false};
    std::int64_t flood_sent{0};
  };

  static constexpr std::uint32_t bit(Device d) noexcept { return 1U << static_cast<unsigned>(d); }
  [[nodiscard]] bool draw(Entry& e) noexcept;
  template <typename Send>
  void emcy_frames(Entry& e, double t_s, Send& send) noexcept {
    const auto d = static_cast<Device>(e.spec.node);
    const bool can_send = (mute_ & bit(d)) == 0U;
    if (!e.emcy_sent && e.active) {
      e.emcy_sent = true;
      if (can_send) {
        send(emcy_frame(d, e.spec.error_code, e.spec.error_register));
        ++counters_.emcy_frames;
      }
    }
    if (e.emcy_sent && !e.reset_sent && !e.active && t_s >= e.spec.start_s) {
      e.reset_sent = true;  // CiA 301: error code 0 = error reset / no error
      if (can_send) {
        send(emcy_frame(d, 0, 0));
        ++counters_.emcy_frames;
      }
    }
  }
  [[nodiscard]] static std::int64_t flood_due(const Entry& e, double until_s) noexcept;
  [[nodiscard]] hal::CanFrame flood_frame(Entry& e) noexcept;

  std::vector<Entry> entries_;
  double pa_per_m_;  // the pressure sensor's own conversion (assumed density · g)
  std::uint32_t mute_{0};            // nothing at all: bus_off, full node_silence, mission_silence
  std::uint32_t dropout_{0};         // data frames only: sensor_dropout
  std::uint32_t heartbeat_only_{0};  // heartbeat only: node_silence with heartbeat_only
  std::uint32_t deaf_{0};            // receives nothing: bus_off
  FaultCounters counters_{};
};

}  // namespace divepilot::sil::devices
