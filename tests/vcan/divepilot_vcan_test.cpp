// The real `divepilot --lockstep` over vcan0 against a scripted responder thread playing every
// device and the mission computer (not the simulator): a few hundred cycles, then the CSV and a
// candump of the bus are checked. Runs as root inside tools/with-vcan.
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bus_readiness.hpp"
#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "divepilot/hal/posix/service_notify.hpp"
#include "divepilot/hal/socketcan/socketcan_port.hpp"
#include "run_command.hpp"
#include "scripted_devices.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace std::chrono_literals;

namespace {

constexpr const char* kIface = "vcan0";
constexpr int kCycles = 300;

// The devices in their own thread on their own socket: answer each SYNC at once.
class Responder {
 public:
  bool start() {
    const std::array<hal::CanFilter, 1> everything{{{0, 0}}};
    if (port_.open(kIface, everything) != hal::socketcan::OpenStatus::kOk) return false;
    devices.send_setpoint = true;  // depth 15 m, arm, then mode DEPTH: the law flies
    devices.send_mode = true;
    devices.arm_syncs = 10;
    thread_ = std::thread([this] {
      while (!stop_.load()) {
        hal::CanFrame f{};
        if (port_.receive(f, clock_.now() + 50ms) != hal::ReceiveStatus::kFrame) continue;
        if (f.id == test::kEndMarkId) {
          marked_.store(true);
          continue;
        }
        devices.handle(port_, f);
        syncs_.store(devices.syncs);
      }
    });
    return true;
  }
  // Every frame sent before the end marker has been handled (one socket receives in bus order).
  bool drain() {
    if (!test::send_end_mark(kIface)) return false;
    const auto deadline = std::chrono::steady_clock::now() + test::kReadyTimeout;
    while (!marked_.load()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(1ms);
    }
    return true;
  }
  // SYNCs answered so far, safe to read from the test's thread.
  std::uint32_t syncs() const { return syncs_.load(); }
  void stop() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  test::ScriptedDevices devices;

 private:
  hal::posix::MonotonicClock clock_;
  hal::socketcan::SocketCanPort port_{clock_};
  std::atomic<bool> stop_{false};
  std::atomic<bool> marked_{false};
  std::atomic<std::uint32_t> syncs_{0};
  std::thread thread_;
};

// candump -L (canplayer format) of the interface into a file, as its own process.
pid_t start_candump(const std::string& path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    // A large receive buffer: divepilot in lockstep runs as fast as the responder answers, and
    // candump writing through UML's hostfs would otherwise fall behind and lose frames.
    execlp("candump", "candump", "-L", "-r", "8388608", kIface, static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

struct Frame {
  std::uint32_t id;
  hal::CanFrame frame;
};

// "(1700000000.123456) vcan0 220#A00F1234" -> id and bytes.
std::vector<Frame> read_candump(const std::string& path) {
  std::vector<Frame> out;
  std::ifstream in(path);
  std::string ts, iface, body;
  while (in >> ts >> iface >> body) {
    const auto hash = body.find('#');
    if (hash == std::string::npos) continue;
    Frame f{};
    f.id = static_cast<std::uint32_t>(std::stoul(body.substr(0, hash), nullptr, 16));
    f.frame.id = f.id;
    const std::string data = body.substr(hash + 1);
    f.frame.dlc = static_cast<std::uint8_t>(data.size() / 2);
    for (std::size_t i = 0; i < f.frame.dlc && i < 8; ++i) {
      f.frame.data[i] = static_cast<std::uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
    }
    out.push_back(f);
  }
  return out;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_GROUP(DivepilotLockstepOverVcan){};

TEST(DivepilotLockstepOverVcan, ThreeHundredCyclesOneSyncAndOneOfEachCommandPerCycle) {
  const std::string dir = test::make_temp_dir();
  const std::string cfg = dir + "/divepilot.toml";
  std::ofstream(cfg) << "[cycle]\nperiod_s = 0.02\n\n[app]\ncan_interface = \"vcan0\"\nlockstep_wait_s = 2.0\n";
  const std::string dump = dir + "/bus.log";
  const int receivers = test::all_ids_receivers();
  const pid_t candump = start_candump(dump);
  CHECK(candump > 0);
  CHECK_TEXT(test::wait_for_all_ids_receivers(receivers + 1), "candump's socket never showed in rcvlist_all");
  Responder responder;
  CHECK(responder.start());

  const test::CommandResult r = test::run_command(test::shell_quote(DIVEPILOT_BINARY) + " --config " +
                                                  test::shell_quote(cfg) + " --lockstep --cycles " +
                                                  std::to_string(kCycles) + " --log " + test::shell_quote(dir));
  // The responder and candump may be far behind (UML, writing through hostfs): both are stopped
  // only once the end marker sent after the run has reached them.
  CHECK_TEXT(responder.drain(), "the responder never saw the end marker");
  responder.stop();
  CHECK_TEXT(test::wait_for_text(dump, " 7FF#"), "candump never recorded the end marker");
  kill(candump, SIGINT);
  int status = 0;
  waitpid(candump, &status, 0);
  LONGS_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
  CHECK_TEXT(r.err.find("300 cycles, 0 overruns") != std::string::npos, r.err.c_str());

  // firmware.csv: one row per cycle, lockstep time, every device answered every cycle.
  const auto rows = read_csv(dir + "/firmware.csv");
  LONGS_EQUAL(kCycles + 1, static_cast<long>(rows.size()));
  const auto& h = rows[0];
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (h[i] == name) return i;
    }
    FAIL(("no column " + name).c_str());
    return std::size_t{0};
  };
  const std::size_t c_time = col("time_s"), c_cycle = col("cycle"), c_missed = col("missed_frames"),
                    c_overrun = col("overrun"), c_mode = col("mode"), c_setpoint = col("depth_setpoint_m");
  for (int k = 0; k < kCycles; ++k) {
    const auto& row = rows[static_cast<std::size_t>(k) + 1];
    LONGS_EQUAL(h.size(), row.size());
    LONGS_EQUAL(k, std::stol(row[c_cycle]));
    DOUBLES_EQUAL(0.02 * k, std::stod(row[c_time]), 1e-9);
    STRCMP_EQUAL("0", row[c_missed].c_str());
    STRCMP_EQUAL("0", row[c_overrun].c_str());
  }
  // The mission computer's MISSION_MODE (depth) and set point (15 m) went through.
  STRCMP_EQUAL("DEPTH", rows.back()[c_mode].c_str());
  DOUBLES_EQUAL(15.0, std::stod(rows.back()[c_setpoint]), 1e-9);

  // The bus: SYNC first, then exactly one plane command, one thruster command and one status per
  // cycle; the orderly stop adds one of each after the last SYNC.
  const auto frames = read_candump(dump);
  std::map<std::uint32_t, int> count;
  for (const auto& f : frames) ++count[f.id];
  if (!frames.empty()) std::printf("candump: %zu frames, first id %03X data0 %u\n", frames.size(), frames[0].id, frames[0].frame.data[0]);
  LONGS_EQUAL(kCycles, count[0x080]);
  LONGS_EQUAL(kCycles + 1, count[0x220]);
  LONGS_EQUAL(kCycles + 1, count[0x221]);
  LONGS_EQUAL(kCycles + 1, count[0x181]);
  LONGS_EQUAL(kCycles + 1, count[0x281]);  // AUTOPILOT_HEALTH after every status
  int syncs = 0;
  std::map<std::uint32_t, int> in_cycle;
  for (const auto& f : frames) {
    if (f.id == 0x080) {
      if (syncs > 0) {
        LONGS_EQUAL(1, in_cycle[0x220]);
        LONGS_EQUAL(1, in_cycle[0x221]);
        LONGS_EQUAL(1, in_cycle[0x181]);
        LONGS_EQUAL(1, in_cycle[0x281]);
      }
      in_cycle.clear();
      ++syncs;
    } else {
      ++in_cycle[f.id];
    }
  }
  // The stop: plane neutral, thruster zero, status idle (decoded like the devices would).
  hal::drivers::SternPlaneServoCommandReceiver servo;
  hal::drivers::ThrusterCommandReceiver thruster;
  hal::drivers::AutopilotStatusReceiver status_rx;
  for (const auto& f : frames) {
    (void)servo.handle(f.frame);
    (void)thruster.handle(f.frame);
    (void)status_rx.handle(f.frame);
  }
  UNSIGNED_LONGS_EQUAL(kCycles + 1, servo.statistics().valid);
  DOUBLES_EQUAL(0.0, servo.latest().angle_rad, 0.0);
  DOUBLES_EQUAL(0.0, thruster.latest().speed_rpm, 0.0);
  CHECK(status_rx.latest().mode == hal::AutopilotMode::kIdle);
  // The responder saw the same traffic.
  UNSIGNED_LONGS_EQUAL(kCycles, responder.devices.syncs);
  UNSIGNED_LONGS_EQUAL(kCycles + 1, responder.devices.servo_commands.statistics().valid);
  test::remove_tree(dir);
}

// SIGTERM in the middle of a flight: exit 0, the log flushed up to the last cycle, and the bus's
// last frames are the orderly stop (plane neutral, thruster zero, status idle).
TEST(DivepilotLockstepOverVcan, SigtermStopsTheVehicleAndFlushesTheLog) {
  const std::string dir = test::make_temp_dir();
  const std::string cfg = dir + "/divepilot.toml";
  std::ofstream(cfg) << "[cycle]\nperiod_s = 0.02\n\n[app]\ncan_interface = \"vcan0\"\n";
  Responder responder;
  CHECK(responder.start());
  hal::posix::ReadinessListener ready;
  std::string error;
  CHECK_TEXT(ready.open(error), error.c_str());
  const std::string err_path = dir + "/stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    setenv("NOTIFY_SOCKET", ready.address().c_str(), 1);
    execl(DIVEPILOT_BINARY, DIVEPILOT_BINARY, "--config", cfg.c_str(), "--lockstep", "--log", dir.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  CHECK(pid > 0);
  CHECK(ready.wait_ready(test::kReadyTimeout, pid) == hal::posix::ReadinessListener::Wait::kReady);
  // Flying now: SIGTERM once it is 100 cycles in.
  const auto deadline = std::chrono::steady_clock::now() + test::kReadyTimeout;
  while (responder.syncs() < 100 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
  CHECK(responder.syncs() >= 100);
  kill(pid, SIGTERM);
  int status = -1;
  waitpid(pid, &status, 0);
  CHECK_TEXT(responder.drain(), "the responder never saw the end marker");
  responder.stop();
  std::ifstream err_in(err_path);
  const std::string err((std::istreambuf_iterator<char>(err_in)), std::istreambuf_iterator<char>());
  CHECK_TEXT(WIFEXITED(status) && WEXITSTATUS(status) == 0, err.c_str());
  CHECK_TEXT(err.find("stopped (SIGTERM)") != std::string::npos, err.c_str());

  const auto rows = read_csv(dir + "/firmware.csv");
  const std::uint32_t syncs = responder.syncs();
  LONGS_EQUAL(syncs + 1, static_cast<long>(rows.size()));  // every cycle flown is in the log
  CHECK(responder.devices.servo_commands.statistics().valid == syncs + 1);  // + the stop
  DOUBLES_EQUAL(0.0, responder.devices.servo_commands.latest().angle_rad, 0.0);
  DOUBLES_EQUAL(0.0, responder.devices.thruster_commands.latest().speed_rpm, 0.0);
  CHECK(responder.devices.status.latest().mode == hal::AutopilotMode::kIdle);
  test::remove_tree(dir);
}

// Determinism (docs/architecture.md): a lockstep run against the same device answers logs the same bits.
TEST(DivepilotLockstepOverVcan, TwoLockstepRunsLogTheSameBits) {
  const std::string dir = test::make_temp_dir();
  const std::string cfg = dir + "/divepilot.toml";
  std::ofstream(cfg) << "[cycle]\nperiod_s = 0.02\n\n[app]\ncan_interface = \"vcan0\"\n";
  std::string logs[2];
  for (int run = 0; run < 2; ++run) {
    Responder responder;
    CHECK(responder.start());
    const std::string out = dir + "/run" + std::to_string(run);
    const test::CommandResult r = test::run_command(test::shell_quote(DIVEPILOT_BINARY) + " --quiet --config " +
                                                    test::shell_quote(cfg) + " --lockstep --cycles 150 --log " +
                                                    test::shell_quote(out));
    responder.stop();
    LONGS_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
    std::ifstream in(out + "/firmware.csv");
    logs[run].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  CHECK(logs[0].size() > 1000);
  CHECK(logs[0] == logs[1]);
  test::remove_tree(dir);
}

// divepilot-latency starts divepilot itself and measures only once it has reported ready; one
// that never does is named, and the tool gives up on its --ready-timeout.
TEST_GROUP(LatencyToolOverVcan){};

TEST(LatencyToolOverVcan, MeasuresTheFlightBinaryItStartedOnceItIsReady) {
  const std::string dir = test::make_temp_dir();
  const std::string cfg = dir + "/divepilot.toml";
  std::ofstream(cfg) << "[cycle]\nperiod_s = 0.02\n\n[app]\ncan_interface = \"vcan0\"\n";
  const test::CommandResult r = test::run_command(test::shell_quote(DIVEPILOT_LATENCY_BINARY) +
                                                  " --samples 100 --warmup 10 -- " +
                                                  test::shell_quote(DIVEPILOT_BINARY) + " --quiet --config " +
                                                  test::shell_quote(cfg));
  LONGS_EQUAL_TEXT(0, r.exit_status, (r.out + r.err).c_str());
  CHECK_TEXT(r.out.find("SYNC -> AUTOPILOT_STATUS (0x181):  n=100 ") != std::string::npos, r.out.c_str());
  CHECK_TEXT(r.out.find("divepilot exit status: 0") != std::string::npos, r.out.c_str());
  test::remove_tree(dir);
}

TEST(LatencyToolOverVcan, ACommandThatNeverReportsReadyIsNamedAfterTheReadyTimeout) {
  const auto t0 = std::chrono::steady_clock::now();
  test::CommandResult r =
      test::run_command(test::shell_quote(DIVEPILOT_LATENCY_BINARY) + " --ready-timeout 2 -- sleep 100");
  LONGS_EQUAL(1, r.exit_status);
  STRCMP_EQUAL("divepilot-latency: sleep was not ready within 2 s (--ready-timeout)\n", r.err.c_str());
  CHECK(std::chrono::steady_clock::now() - t0 < 90s);  // it did not wait for the sleep
  r = test::run_command(test::shell_quote(DIVEPILOT_LATENCY_BINARY) + " -- sh -c 'exit 4'");
  LONGS_EQUAL(1, r.exit_status);
  STRCMP_EQUAL("divepilot-latency: sh exited with status 4 before it was ready\n", r.err.c_str());
}
