// divepilot-latency: end-to-end latency of the flight binary on a CAN interface.
// Plays every sensor device (and the mission computer at 10 Hz, so the law flies in depth mode):
// answers each SYNC at once with the seven sensor frames, and measures, from the kernel receive
// stamps of one socket, the time from SYNC on the bus to the cycle's last command frame
// (THRUSTER_COMMAND 0x221) and to its AUTOPILOT_STATUS (0x181, the last frame of a cycle).
// Optionally starts divepilot itself (the command after `--`) and stops it with SIGINT at the end.
// A benchmark, not a test: it reports numbers and asserts nothing about them.

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <cstring>

#include "app/cli_checks.hpp"

#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "divepilot/hal/posix/service_notify.hpp"

namespace {

using namespace divepilot::hal;
using namespace std::chrono_literals;
namespace drivers = divepilot::hal::drivers;

// One CAN_RAW socket with SO_TIMESTAMPNS. The measurement uses the raw kernel receive stamps of
// the SYNC and of the commands, all on one kernel clock, so their difference is exact; mapping
// each stamp onto CLOCK_MONOTONIC (as SocketCanPort does for the cycle) reads two clocks per
// frame, and a preemption between the two reads (frequent in UML on a loaded host) would show up
// as latency. The responder's own frames go out on the same socket (not looped back to it).
class RawCan {
 public:
  bool open(const std::string& iface, std::string& error) {
    fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd_ < 0) return fail(error, "socket(PF_CAN): " + std::string(std::strerror(errno)) + " (run under tools/with-vcan)");
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
    if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) return fail(error, iface + ": " + std::strerror(errno));
    const std::array<can_filter, 4> filters{{{0x080, CAN_SFF_MASK}, {0x220, CAN_SFF_MASK}, {0x221, CAN_SFF_MASK}, {0x181, CAN_SFF_MASK}}};
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(), static_cast<socklen_t>(sizeof(can_filter) * filters.size()));
    const int on = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return fail(error, iface + ": bind: " + std::strerror(errno));
    return true;
  }
  // Waits up to `timeout_ms`; false when nothing came. `stamp` is the kernel receive time.
  bool receive(CanFrame& out, Nanoseconds& stamp, int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    can_frame cf{};
    iovec iov{&cf, sizeof cf};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    if (::recvmsg(fd_, &msg, 0) != static_cast<ssize_t>(sizeof cf)) return false;
    stamp = Nanoseconds{0};
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec ts{};
        std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
        stamp = std::chrono::seconds{ts.tv_sec} + Nanoseconds{ts.tv_nsec};
      }
    }
    out = CanFrame{};
    out.id = cf.can_id & CAN_SFF_MASK;
    out.dlc = cf.len;
    std::memcpy(out.data.data(), cf.data, 8);
    return true;
  }
  void send(const CanFrame& f) {
    can_frame cf{};
    cf.can_id = f.id;
    cf.len = f.dlc;
    std::memcpy(cf.data, f.data.data(), 8);
    (void)!::write(fd_, &cf, sizeof cf);
  }
  ~RawCan() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  static bool fail(std::string& error, const std::string& what) {
    error = what;
    return false;
  }
  int fd_{-1};
};

struct Devices {
  drivers::PressureSensorDevice pressure;
  drivers::AttitudeSensorDevice attitude;
  drivers::SternPlaneServoDevice servo;
  drivers::ThrusterDevice thruster;
  drivers::DownEchoSounderDevice echo_down;
  drivers::AheadEchoSounderDevice echo_ahead;
  drivers::SpeedLogDevice speed_log;
  drivers::MissionSetpointSender setpoint;
  drivers::MissionModeSender mode;
  double plane_rad{0.0};

  template <typename Tx, typename V>
  static void put(RawCan& port, Tx& tx, const V& v) {
    CanFrame f{};
    if (tx.encode(v, f).ok()) port.send(f);
  }
  void answer(RawCan& port, std::uint64_t sync_index) {
    put(port, pressure, PressureReading{{}, 101'325.0 + 1025.0 * 9.80665 * 10.0, 12.0, 0});
    put(port, attitude, AttitudeReading{{}, 0.001, 0.02, 0.0, 0});
    put(port, servo, SternServoFeedback{{}, plane_rad, 1.0, 0});
    put(port, thruster, ThrusterFeedback{{}, 500.0, 5.0, 0});
    put(port, echo_down, EchoSounderReading{{}, 20.0, 90.0, 0});
    put(port, echo_ahead, EchoSounderReading{{}, 21.0, 90.0, 0});
    put(port, speed_log, SpeedLogReading{{}, 1.5, 0});
    if (sync_index % 5 == 0) {  // 10 Hz at 50 Hz cycles, like the mission computer
      put(port, setpoint, MissionSetpoints{{}, 15.0, 10.0, 1.5});
      put(port, mode, MissionModeRequest{{}, ModeRequestCode::kDepth, 0.0});
    }
  }
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void report(const char* what, const std::vector<double>& us) {
  if (us.empty()) {
    std::printf("%-34s no samples\n", what);
    return;
  }
  double sum = 0.0;
  for (double x : us) sum += x;
  std::printf("%-34s n=%zu  median %.0f us  p99 %.0f us  max %.0f us  min %.0f us  mean %.0f us\n", what, us.size(),
              percentile(us, 0.5), percentile(us, 0.99), *std::max_element(us.begin(), us.end()),
              *std::min_element(us.begin(), us.end()), sum / static_cast<double>(us.size()));
}

}  // namespace

int main(int argc, char** argv) {
  std::string iface = "vcan0";
  std::size_t samples = 1000;
  std::size_t warmup = 50;
  double timeout_s = 120.0;
  double ready_timeout_s = 120.0;
  std::vector<std::string> command;
  CLI::App cli{
      "divepilot-latency: plays every sensor device on IFACE, answering each SYNC at once, and reports the\n"
      "time from SYNC on the bus to the last command frame (0x221) and to AUTOPILOT_STATUS (0x181) of the\n"
      "same cycle, from kernel receive stamps: median, p99, max, sample count. divepilot must run in real\n"
      "time on the same interface; give its command line after `--` to have it started and stopped here: it is\n"
      "then given NOTIFY_SOCKET, and the measurement (and --timeout) starts when it reports READY=1.\n"
      "Exit status: 0 when all samples were taken, 1 otherwise, 2 for bad usage.",
      "divepilot-latency"};
  cli.add_option("--can", iface, "CAN interface (default vcan0)")->type_name("IFACE");
  cli.add_option("--samples", samples, "Cycles to measure after the warm-up (default 1000)")
      ->check(divepilot::app::cli::unsigned_range(1, 100'000'000));
  cli.add_option("--warmup", warmup, "Cycles ignored first (default 50)")->check(divepilot::app::cli::unsigned_range());
  cli.add_option("--timeout", timeout_s, "Give up after S seconds of wall time (default 120)")
      ->type_name("S")
      ->check(divepilot::app::cli::finite_range(0.001, 1e6));
  cli.add_option("--ready-timeout", ready_timeout_s,
                 "With a command: give up if it has not reported ready after S seconds (default 120)")
      ->type_name("S")
      ->check(divepilot::app::cli::finite_range(0.001, 1e6));
  cli.add_option("command", command, "divepilot command line to start (after --)");
  divepilot::app::cli::add_version_flag(cli, "divepilot-latency");
  if (const auto done = divepilot::app::cli::parse(cli, argc, argv, "divepilot-latency")) return *done;

  posix::MonotonicClock clock;
  RawCan port;
  if (std::string error; !port.open(iface, error)) {
    std::fprintf(stderr, "divepilot-latency: %s\n", error.c_str());
    return 1;
  }

  pid_t child = -1;
  if (!command.empty()) {
    posix::ReadinessListener ready;
    if (std::string error; !ready.open(error)) {
      std::fprintf(stderr, "divepilot-latency: %s\n", error.c_str());
      return 1;
    }
    child = fork();
    if (child == 0) {
      setenv("NOTIFY_SOCKET", ready.address().c_str(), 1);
      std::vector<char*> args;
      for (auto& a : command) args.push_back(a.data());
      args.push_back(nullptr);
      execvp(args[0], args.data());
      std::perror("divepilot-latency: exec");
      _exit(127);
    }
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(ready_timeout_s));
    const auto r = ready.wait_ready(wait, child);
    if (r != posix::ReadinessListener::Wait::kReady) {
      int st = 0;
      if (r != posix::ReadinessListener::Wait::kExited) kill(child, SIGTERM);
      waitpid(child, &st, 0);
      if (r == posix::ReadinessListener::Wait::kExited) {
        std::fprintf(stderr, "divepilot-latency: %s exited with status %d before it was ready\n", command[0].c_str(),
                     WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st));
      } else {
        std::fprintf(stderr, "divepilot-latency: %s was not ready within %g s (--ready-timeout)\n", command[0].c_str(),
                     ready_timeout_s);
      }
      return 1;
    }
  }

  Devices devices;
  drivers::SternPlaneServoCommandReceiver servo_rx;
  std::vector<double> to_command, to_status;
  to_command.reserve(samples);
  to_status.reserve(samples);
  std::uint64_t syncs = 0, incomplete = 0;
  Nanoseconds sync_stamp{0}, command_stamp{0};
  bool have_command = false, in_cycle = false;
  const Nanoseconds give_up = clock.now() + std::chrono::duration_cast<Nanoseconds>(std::chrono::duration<double>(timeout_s));
  while (to_status.size() < samples && clock.now() < give_up) {
    CanFrame f{};
    Nanoseconds stamp{0};
    if (!port.receive(f, stamp, 200)) continue;
    f.stamp = stamp;
    if (drivers::sync_counter(f)) {
      devices.answer(port, syncs);  // at once: the latency measured is the autopilot's, plus one reply
      if (in_cycle) ++incomplete;   // the previous cycle never sent its status
      ++syncs;
      sync_stamp = f.stamp;
      in_cycle = true;
      have_command = false;
    } else if (in_cycle && f.id == 0x220) {
      if (servo_rx.handle(f) == drivers::FrameStatus::kValid) devices.plane_rad = servo_rx.latest().angle_rad;
    } else if (in_cycle && f.id == 0x221) {
      command_stamp = f.stamp;
      have_command = true;
    } else if (in_cycle && f.id == 0x181) {
      in_cycle = false;
      if (syncs <= warmup || !have_command) continue;
      to_command.push_back(std::chrono::duration<double, std::micro>(command_stamp - sync_stamp).count());
      to_status.push_back(std::chrono::duration<double, std::micro>(f.stamp - sync_stamp).count());
    }
  }

  int child_status = 0;
  if (child > 0) {
    kill(child, SIGINT);
    waitpid(child, &child_status, 0);
  }
  std::printf("divepilot-latency on %s: %llu SYNCs, %zu warm-up, %llu cycles without a status frame\n", iface.c_str(),
              static_cast<unsigned long long>(syncs), warmup, static_cast<unsigned long long>(incomplete));
  report("SYNC -> last command (0x221):", to_command);
  report("SYNC -> AUTOPILOT_STATUS (0x181):", to_status);
  if (child > 0) {
    std::printf("divepilot exit status: %d\n", WIFEXITED(child_status) ? WEXITSTATUS(child_status) : -1);
  }
  return to_status.size() == samples ? 0 : 1;
}
