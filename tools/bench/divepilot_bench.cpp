// divepilot-bench: wall time per step of each dive-plane law, of the default pipeline, of the whole
// core (Autopilot::step in DEPTH mode) and of the whole cycle (FlightCycle: collect and decode the
// frames, step, encode and send, on the in-memory CAN bus). Own harness, not Google Benchmark.
//
// Method, the same for every row:
//  - Steps are timed in BATCHES of --batch-size consecutive steps (default 1000): one
//    steady_clock read before a batch, one after it, no clock read inside. A row reports, over its
//    --batches batches (default 1000), the median, the p99 (nearest rank) and the max of
//    batch time / batch size, in ns per step. Nothing is subtracted: the two clock reads of a batch
//    (their cost is measured and printed, ~20-30 ns) are in it, i.e. cost / batch size per step.
//  - A figure is an average over the steps of a batch, so one slow step inside a batch is spread
//    over the batch: the p99 and max are the tails of batch averages, not of single steps (the
//    self-tuning law's RLS update and re-design, 1 cycle in 25, raises every batch alike).
//  - Laws, pipelines and autopilot.*: record and replay, to keep the plant out of the timed region
//    without a clock read per step. For each batch the object is copied, the original flies the
//    batch in closed loop with its plant (untimed) while the inputs of each step are recorded, then
//    the copy is stepped over the recorded inputs (timed). The copy starts from the same state and
//    sees the same inputs, so it computes the same steps; its outputs are compared bit for bit
//    with the closed-loop ones (a mismatch fails the run). The untimed closed-loop batch is timed
//    too (plant, input building and recording included) and printed below the table as a check.
//  - flight_cycle.<law>: the cycle cannot be replayed (it sends and receives through the bus), so
//    the timed step is the whole single-threaded lockstep cycle INCLUDING the vehicle's CAN nodes:
//    begin() (SYNC), the nodes answer (the vehicle model advances, seven sensor frames, set points,
//    heartbeats), finish() (collect, decode, Autopilot::step, encode, send, push the log record),
//    the nodes decode the commands. flight_cycle.devices is the nodes' part alone, replayed: a copy
//    of the nodes handed the frames they read in a recorded batch, answering on a port alone on its
//    own bus. Subtract it from flight_cycle.smc for the autopilot node's own work (approximately:
//    the nodes' receive() calls stay in the difference, their frames' delivery into the
//    autopilot's queue too). The log ring is emptied between batches (the logging thread's work),
//    so every push in a batch succeeds.
//  - Batches run back to back: caches and branch predictors are warm, as in a tight loop, not as
//    in a 50 Hz cycle that shares the core with other work. Run it from a Release build; the
//    machine's load shows in the tails. No test asserts on these figures.

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli_checks.hpp"
#include "autopilot/autopilot.hpp"
#include "autopilot/law_table.hpp"
#include "bench_vehicle.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "core/rls.hpp"
#include "model/arx_model.hpp"

namespace {

using namespace divepilot;
using namespace divepilot::control;
using Clock = std::chrono::steady_clock;

// ---- the law rows' plant: Cristi1990's nominal model in feet (U0 = 6 ft/s), 100 ft set point ----

const model::DivePlaneModel kNominal{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;
const model::StateVector kRef(0.0, 0.0, 100.0);

struct Plant {
  model::StateMatrix ad;
  model::StateVector bd;
  model::StateVector x = model::StateVector::Zero();
  void step(double delta) { x = ad * x + bd * delta; }
};

Plant make_plant() {
  ObserverDesign od;
  (void)design_observer(kNominal, MeasuredChannels{}, {-4.5, -4.75, -4.95}, kPeriod, od);
  return {od.ad, od.bd};
}

double prbs(std::uint32_t& state, long k) {
  if (k % 250 == 0) state = state * 1664525u + 1013904223u;
  return (state >> 31) ? 0.1 : -0.1;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const model::StateVector& a, const model::StateVector& b) {
  return same_bits(a(0), b(0)) && same_bits(a(1), b(1)) && same_bits(a(2), b(2));
}

// ---- sizes, rows, statistics ----------------------------------------------------------------------

struct Sizes {
  long batches{1000};
  long batch_size{1000};
  long warmup{20000};
};

struct Row {
  std::string name;
  std::string description;
  std::vector<double> per_step_ns;  // one figure per batch: batch time / batch size
  double closed_loop_median_ns{-1.0};  // the untimed closed-loop batches (replayed rows), else -1
  std::string closed_loop_what{"untimed closed-loop batches (environment and recording included)"};
  std::string notes;
  bool failed{false};
};

Row make_row(std::string name, std::string description) {
  Row row;
  row.name = std::move(name);
  row.description = std::move(description);
  return row;
}

struct Stats {
  double median{0.0}, p99{0.0}, max{0.0};
};

Stats stats(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
  return {at(0.5), at(0.99), v.back()};
}

double ns_per_step(Clock::duration d, long n) {
  return std::chrono::duration<double, std::nano>(d).count() / static_cast<double>(n);
}

// Median cost of one batch's two clock reads (an empty batch), for the header line; not subtracted.
double clock_pair_ns() {
  std::vector<double> v(10001);
  for (double& x : v) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    x = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  return stats(v).median;
}

// Record and replay (see the header). `live` flies in closed loop: input(k) builds step k's input
// from the environment, step(sys, in) is the timed call, feedback(out, k) moves the environment.
// Steps k0 .. k0 + warmup - 1 are the warm-up.
template <class Sys, class In, class Out, class Input, class Step, class Feedback, class Same>
void replay(const Sizes& z, long k0, Sys& live, Input&& input, Step&& step, Feedback&& feedback, Same&& same,
            Row& row) {
  const auto n = static_cast<std::size_t>(z.batch_size);
  std::vector<In> in(n);
  std::vector<Out> live_out(n);
  std::vector<Out> timed_out(n);
  long k = k0;
  for (; k < k0 + z.warmup; ++k) {
    const In x = input(k);
    feedback(step(live, x), k);
  }
  std::vector<double> live_ns;
  long mismatches = 0;
  for (long b = 0; b < z.batches; ++b) {
    Sys timed(live);  // the state at the start of the batch
    const auto l0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i, ++k) {
      in[i] = input(k);
      live_out[i] = step(live, in[i]);
      feedback(live_out[i], k);
    }
    const auto l1 = Clock::now();
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) timed_out[i] = step(timed, in[i]);
    const auto t1 = Clock::now();
    row.per_step_ns.push_back(ns_per_step(t1 - t0, z.batch_size));
    live_ns.push_back(ns_per_step(l1 - l0, z.batch_size));
    for (std::size_t i = 0; i < n; ++i) {
      if (!same(live_out[i], timed_out[i])) ++mismatches;
    }
  }
  row.closed_loop_median_ns = stats(live_ns).median;
  if (mismatches > 0) {
    row.failed = true;
    row.notes += (row.notes.empty() ? "" : "; ") + std::string("REPLAY MISMATCH in ") + std::to_string(mismatches) +
                 " steps: the timed copy did not compute what the closed loop did";
  }
}

void note(Row& row, const std::string& text) { row.notes += (row.notes.empty() ? "" : "; ") + text; }

std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// ---- the law and pipeline rows (as before: same laws, plants and excitation) -----------------------

Row smc_row(const Sizes& z) {
  Row row = make_row("smc", "sliding-mode law (Cristi1990), closed loop on the linear model, 100 ft step");
  SlidingModeDesign d;
  (void)design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d);
  SlidingModeController smc(d, {4.0, 0.4, 0.4});
  Plant p = make_plant();
  replay<SlidingModeController, model::StateVector, double>(
      z, 0, smc, [&](long) { return model::StateVector(p.x - kRef); },
      [](SlidingModeController& c, const model::StateVector& e) { return c.step(e); },
      [&](double u, long) { p.step(u); }, [](double a, double b) { return same_bits(a, b); }, row);
  return row;
}

struct ObserverIn {
  model::StateVector y;
  double u;
};

Row observer_row(const Sizes& z) {
  Row row = make_row("observer", "Luenberger observer, depth measured, PRBS-driven plant");
  ObserverDesign od;
  (void)design_observer(kNominal, MeasuredChannels{}, {-6.57, -6.85, -7.13}, kPeriod, od);
  LuenbergerObserver obs(od);
  Plant p = make_plant();
  double u = 0.0;
  std::uint32_t s = 5;
  replay<LuenbergerObserver, ObserverIn, double>(
      z, 0, obs, [&](long) { return ObserverIn{model::StateVector(0, 0, p.x(2)), u}; },
      [](LuenbergerObserver& o, const ObserverIn& in) { return o.update(in.y, in.u)(0); },
      [&](double, long k) {
        u = prbs(s, k);
        p.step(u);
      },
      [](double a, double b) { return same_bits(a, b); }, row);
  return row;
}

Row adaptive_row(const Sizes& z) {
  Row row = make_row("adaptive_smc", "adaptive sliding-mode law (Cristi1990, sec. IV), closed loop, 100 ft step");
  AdaptiveSmcDesign d;
  (void)design_adaptive_smc(kNominal, {-0.5, -0.25, -0.27}, d);
  AdaptiveSmcGains g;
  g.k_lower = d.k_nominal.array() - 10.0;
  g.k_upper = d.k_nominal.array() + 10.0;
  AdaptiveSlidingModeController asmc(d, g, kPeriod);
  Plant p = make_plant();
  replay<AdaptiveSlidingModeController, model::StateVector, double>(
      z, 0, asmc, [&](long) { return model::StateVector(p.x - kRef); },
      [](AdaptiveSlidingModeController& c, const model::StateVector& e) { return c.step(e); },
      [&](double u, long) { p.step(u); }, [](double a, double b) { return same_bits(a, b); }, row);
  return row;
}

struct RlsIn {
  core::Rls<4>::Vec phi;
  double y;
};

Row rls_row(const Sizes& z) {
  Row row = make_row("rls_update", "one RLS update of 4 parameters (PRBS regressor) and the estimate");
  core::Rls<4> rls(core::RlsConfig<4>{});
  std::uint32_t s = 9;
  replay<core::Rls<4>, RlsIn, double>(
      z, 0, rls, [&](long k) { return RlsIn{core::Rls<4>::Vec(prbs(s, k), 0.3, 0.1, -0.2), 0.25}; },
      [](core::Rls<4>& r, const RlsIn& in) {
        r.update(in.phi, in.y);
        return r.estimate()(0);
      },
      [](double, long) {}, [](double a, double b) { return same_bits(a, b); }, row);
  return row;
}

SelfTuningConfig self_tuning_config() {
  SelfTuningConfig c;
  c.rls.initial_covariance = 1e8;
  c.rls.trace_ceiling = 1e9;
  c.rls.excitation_threshold = 1e-9;
  c.rls.lower = core::Rls<4>::Vec(0.0, -1.0, -1.0, -1.0);
  c.rls.upper = core::Rls<4>::Vec(2.0, 0.0, 1.0, 1.0);
  (void)model::continuous_to_arx(kNominal, kPeriod * c.decimation, c.initial);
  c.min_samples = 40;
  c.residual_ms_max = 1e-6;
  return c;
}

struct SelfTuningIn {
  model::StateVector e;
  double q;
  double u;
};

Row self_tuning_row(const Sizes& z) {
  Row row = make_row("self_tuning_smc", "self-tuning SMC (RLS every 25 cycles, on-line re-design), PRBS-driven plant");
  SlidingModeDesign d;
  (void)design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d);
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, self_tuning_config());
  Plant p = make_plant();
  double u = 0.0;
  std::uint32_t s = 11;
  replay<SelfTuningSmc, SelfTuningIn, double>(
      z, 0, st, [&](long) { return SelfTuningIn{p.x - kRef, p.x(0), u}; },
      [](SelfTuningSmc& c, const SelfTuningIn& in) { return c.step(in.e, in.q, in.u); },
      [&](double, long k) {
        u = prbs(s, k);
        p.step(u);
      },
      [](double a, double b) { return same_bits(a, b); }, row);
  note(row, "on-line re-designs (closed loop, warm-up included): " + std::to_string(st.redesigns()));
  return row;
}

// The default pipeline identifies at T_id = 0.5 s (decimation 25): 1 cycle in 25 carries the RLS
// update and the re-design. Decimation 1 runs both in every cycle (the worst case of the same code).
struct Pipeline {
  LuenbergerObserver obs;
  SelfTuningSmc st;
  SternPlaneServo servo;
  double applied{0.0};
  double step(const model::StateVector& x, const model::StateVector& ref) {
    const model::StateVector& xh = obs.update(x, applied);
    applied = servo.step(st.step(xh - ref, x(0), applied));
    return applied;
  }
};

struct PipelineIn {
  model::StateVector x;
  model::StateVector ref;
};

Row pipeline_row(const Sizes& z, int decimation) {
  Row row = make_row("pipeline.decimation_" + std::to_string(decimation),
          decimation == 25 ? "observer + RLS/self-tuning SMC (T_id 0.5 s) + stern-plane servo model"
                           : "the same pipeline with RLS and re-design in every cycle (decimation 1)");
  SelfTuningConfig cp = self_tuning_config();
  cp.decimation = decimation;
  (void)model::continuous_to_arx(kNominal, kPeriod * decimation, cp.initial);
  cp.min_samples = 40 * 25 / decimation;
  SlidingModeDesign d;
  (void)design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d);
  MeasuredChannels ch;
  ch.pitch = true;
  ObserverDesign od;
  (void)design_observer(kNominal, ch, {-4.5, -4.75, -4.95}, kPeriod, od);
  Pipeline pl{LuenbergerObserver(od), SelfTuningSmc(d, {4.0, 0.4, 0.4}, cp),
              SternPlaneServo({0.4, 0.35, 0.1, 1.0, 0.0}, kPeriod), 0.0};
  Plant p = make_plant();
  std::uint32_t s = 13;
  // Set point toggles 100 ft <-> 0 ft every 200 s so the loop keeps manoeuvring.
  replay<Pipeline, PipelineIn, double>(
      z, 0, pl,
      [&](long k) { return PipelineIn{p.x, model::StateVector(0.0, 0.0, ((k / 10000) % 2) ? 0.0 : 100.0)}; },
      [](Pipeline& q, const PipelineIn& in) { return q.step(in.x, in.ref); },
      [&](double u, long k) { p.step(u + 0.01 * prbs(s, k)); }, [](double a, double b) { return same_bits(a, b); },
      row);
  note(row, "on-line re-designs (closed loop, warm-up included): " + std::to_string(pl.st.redesigns()));
  return row;
}

// ---- Autopilot::step ----------------------------------------------------------------------------

bool same_outputs(const autopilot::Outputs& a, const autopilot::Outputs& b) {
  return same_bits(a.plane_cmd_rad, b.plane_cmd_rad) && same_bits(a.thruster_cmd_rpm, b.thruster_cmd_rpm) &&
         a.mode == b.mode && a.faults == b.faults && same_bits(a.law_diagnostic, b.law_diagnostic) &&
         same_bits(a.est_depth_m, b.est_depth_m) && same_bits(a.depth_reference_m, b.depth_reference_m) &&
         same_bits(a.plane_expected_rad, b.plane_expected_rad);
}

Row autopilot_row(const Sizes& z, autopilot::Law law) {
  Row row = make_row(std::string("autopilot.") + autopilot::to_string(law),
          std::string("Autopilot::step in DEPTH (health monitor, failsafes, modes, observer, guidance, ") +
              autopilot::to_string(law) + ", actuator models), Inputs from the vehicle model");
  const autopilot::AutopilotConfig c = bench::vehicle_config(law);
  autopilot::Autopilot ap;
  const core::DesignStatus st = ap.init(c);
  if (!st.ok()) {
    row.failed = true;
    note(row, std::string("init failed: ") + st.message);
    return row;
  }
  bench::InputsDriver driver(c);
  // Bring-up, untimed: out of BOOT, ARM, DEPTH, as the mission computer does.
  long k = 0;
  for (; k < 500 && ap.mode() != autopilot::Mode::depth; ++k) driver.apply(ap.step(driver.next(k)));
  if (ap.mode() != autopilot::Mode::depth) {
    row.failed = true;
    note(row, "never reached DEPTH");
    return row;
  }
  long off_nominal = 0;
  double z_min = 1e9, z_max = -1e9;
  replay<autopilot::Autopilot, autopilot::Inputs, autopilot::Outputs>(
      z, k, ap, [&](long j) { return driver.next(j); },
      [](autopilot::Autopilot& a, const autopilot::Inputs& in) { return a.step(in); },
      [&](const autopilot::Outputs& out, long) {
        if (out.mode != autopilot::Mode::depth || out.faults != 0U) ++off_nominal;
        z_min = std::min(z_min, out.depth_m);
        z_max = std::max(z_max, out.depth_m);
        driver.apply(out);
      },
      same_outputs, row);
  if (off_nominal > 0) {
    row.failed = true;
    note(row, std::to_string(off_nominal) + " steps not in DEPTH or with a fault");
  } else {
    note(row, "DEPTH and no fault in every step");
  }
  note(row, "depth flown over the run (warm-up included) " + fixed1(z_min) + " to " + fixed1(z_max) + " m");
  return row;
}

// ---- FlightCycle -----------------------------------------------------------------------------------

std::unique_ptr<bench::CycleRig> flying_rig(autopilot::Law law, const Sizes& z, Row& row, long& bad) {
  auto rig = std::make_unique<bench::CycleRig>(law);
  if (!rig->ok || !rig->bring_up()) {
    row.failed = true;
    note(row, rig->ok ? "never reached DEPTH" : "autopilot init or bus attach failed");
    return nullptr;
  }
  (void)rig->drain_log();  // the bring-up's records
  for (long k = 0; k < z.warmup; ++k) {
    rig->step();
    if (k % 1000 == 999) bad += rig->drain_log();
  }
  bad += rig->drain_log();
  return rig;
}

void check_cycles(Row& row, const bench::CycleRig& rig, long bad) {
  const std::uint64_t drops = rig.cycle->statistics().log_drops;
  if (bad > 0 || drops > 0) {
    row.failed = true;
    note(row, std::to_string(bad) + " cycles not in DEPTH, with a fault or with a missing frame, " +
                  std::to_string(drops) + " log records dropped");
  } else {
    note(row, "DEPTH, no fault, every device frame and every log record in every cycle");
  }
  note(row, "depth flown over the run (warm-up included) " + fixed1(rig.depth_min_m) + " to " + fixed1(rig.depth_max_m) + " m");
}

Row flight_cycle_row(const Sizes& z, autopilot::Law law) {
  Row row = make_row(std::string("flight_cycle.") + autopilot::to_string(law),
          std::string("FlightCycle begin + finish (") + autopilot::to_string(law) +
              "), memory bus, lockstep, INCLUDING the vehicle's CAN nodes (see flight_cycle.devices)");
  long bad = 0;
  auto rig = flying_rig(law, z, row, bad);
  if (!rig) return row;
  for (long b = 0; b < z.batches; ++b) {
    const auto t0 = Clock::now();
    for (long i = 0; i < z.batch_size; ++i) rig->step();
    const auto t1 = Clock::now();
    row.per_step_ns.push_back(ns_per_step(t1 - t0, z.batch_size));
    bad += rig->drain_log();  // the logging thread's work, between batches
  }
  check_cycles(row, *rig, bad);
  return row;
}

Row devices_row(const Sizes& z) {
  Row row = make_row("flight_cycle.devices",
          "the vehicle's CAN nodes alone (flight_cycle.smc's), replayed: answer SYNC, decode the commands");
  long bad = 0;
  auto rig = flying_rig(autopilot::law_id<control::SmcLaw>, z, row, bad);
  if (!rig) return row;
  hal::memory::MemoryBus alone;  // the copy's answers go nowhere (no other port on this bus)
  hal::memory::MemoryCanPort sink{alone, rig->clock, bench::CycleRig::everything};
  const auto n = static_cast<std::size_t>(z.batch_size);
  std::vector<hal::CanFrame> trace;
  trace.reserve(n * 24);
  std::vector<std::size_t> starts(n + 1);
  std::vector<double> live_ns;
  long mismatches = 0;
  for (long b = 0; b < z.batches; ++b) {
    bench::BusDevices timed = rig->devices;
    trace.clear();
    rig->devices.trace = &trace;
    const auto l0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      starts[i] = trace.size();
      rig->step();
    }
    const auto l1 = Clock::now();
    starts[n] = trace.size();
    rig->devices.trace = nullptr;
    bad += rig->drain_log();
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = starts[i]; j < starts[i + 1]; ++j) timed.handle(sink, trace[j]);
    }
    const auto t1 = Clock::now();
    row.per_step_ns.push_back(ns_per_step(t1 - t0, z.batch_size));
    live_ns.push_back(ns_per_step(l1 - l0, z.batch_size));
    const bench::BusDevices& live = rig->devices;
    if (timed.syncs != live.syncs || !same_bits(timed.v.x, live.v.x) || !same_bits(timed.v.plane_rad, live.v.plane_rad) ||
        timed.servo_commands.statistics().valid != live.servo_commands.statistics().valid ||
        timed.status.statistics().valid != live.status.statistics().valid ||
        timed.health.statistics().valid != live.health.statistics().valid) {
      ++mismatches;
    }
  }
  row.closed_loop_median_ns = stats(live_ns).median;
  row.closed_loop_what = "the recorded batches (the whole flight_cycle.smc step, tracing included)";
  check_cycles(row, *rig, bad);
  if (mismatches > 0) {
    row.failed = true;
    note(row, "REPLAY MISMATCH in " + std::to_string(mismatches) + " batches");
  }
  return row;
}

// ---- the case table, options, output ---------------------------------------------------------------

struct Case {
  std::string name;
  std::function<Row(const Sizes&)> run;
};

std::vector<Case> all_cases() {
  using autopilot::Law;
  std::vector<Case> cases{
      {"smc", smc_row},
      {"observer", observer_row},
      {"adaptive_smc", adaptive_row},
      {"rls_update", rls_row},
      {"self_tuning_smc", self_tuning_row},
      {"pipeline.decimation_25", [](const Sizes& z) { return pipeline_row(z, 25); }},
      {"pipeline.decimation_1", [](const Sizes& z) { return pipeline_row(z, 1); }},
  };
  // One autopilot row per law of the registry, so a law added there is timed here too.
  for (const autopilot::LawEntry& e : autopilot::kLaws) {
    const Law law = e.id;
    cases.push_back({"autopilot." + std::string(e.name), [law](const Sizes& z) { return autopilot_row(z, law); }});
  }
  constexpr Law smc = autopilot::law_id<control::SmcLaw>;
  constexpr Law self_tuning = autopilot::law_id<control::SelfTuningSmcLaw>;
  cases.push_back({"flight_cycle.smc", [](const Sizes& z) { return flight_cycle_row(z, smc); }});
  cases.push_back({"flight_cycle.self_tuning_smc", [](const Sizes& z) { return flight_cycle_row(z, self_tuning); }});
  cases.push_back({"flight_cycle.devices", devices_row});
  return cases;
}

// "NAME" selects the case NAME and every case NAME.*.
bool selects(const std::string& filter, const std::string& name) {
  return name == filter || (name.size() > filter.size() && name.compare(0, filter.size(), filter) == 0 &&
                            name[filter.size()] == '.');
}

struct BadInput {
  std::string message;
};

long parse_count(const char* option, const std::string& text, long lo, long hi) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  const std::string accepted = " (accepted: a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ")";
  if (text.empty() || ec == std::errc::invalid_argument || (ec == std::errc{} && p != end)) {
    throw BadInput{std::string(option) + " '" + text + "' is not a whole number" + accepted};
  }
  if (ec == std::errc::result_out_of_range || v < lo || v > hi) {
    throw BadInput{std::string(option) + " '" + text + "' is out of range" + accepted};
  }
  return v;
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(ch));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

constexpr long kMaxBatches = 1000000;
constexpr long kMaxBatchSize = static_cast<long>(app::kLogRingCapacity);  // every log push of a batch succeeds
constexpr long kMaxWarmup = 100000000;

const char* const kMethod =
    "Steps are timed in batches of consecutive steps, one steady_clock read before and one after each batch; "
    "per-step figure = batch time / steps per batch; median, p99 (nearest rank) and max over the batches; "
    "nothing subtracted (the two clock reads are in every batch). Laws, pipelines and autopilot.*: the object "
    "is copied, the original flies the batch in closed loop with its plant (untimed, inputs recorded), the copy "
    "is timed over the recorded inputs and its outputs must match bit for bit. flight_cycle.<law>: the whole "
    "lockstep cycle on the memory bus including the vehicle's CAN nodes; flight_cycle.devices: those nodes "
    "alone, replayed, to subtract.";

int run(int argc, char** argv) {
  CLI::App app{
      "divepilot-bench: wall time per step of each dive-plane law, of the default pipeline, of the whole core\n"
      "(Autopilot::step in DEPTH mode) and of the whole cycle (FlightCycle on the in-memory CAN bus).\n"
      "Method: steps are timed in BATCHES (--batches x --batch-size consecutive steps per case after\n"
      "--warmup untimed ones), one steady_clock read before and one after each batch, none inside. Per-step\n"
      "figures are batch time / batch size: median, p99 (nearest rank) and max over the batches. Nothing is\n"
      "subtracted: the two clock reads per batch (cost printed, ~20-30 ns) add cost/batch-size per step. A\n"
      "batch average hides a single slow step inside the batch.\n"
      "Laws, pipelines, autopilot.*: record and replay, so the plant is not timed: the object is copied, the\n"
      "original flies the batch in closed loop (untimed, inputs recorded), the copy is timed over the recorded\n"
      "inputs and must produce the same outputs bit for bit (else exit 1). flight_cycle.<law>: the whole\n"
      "lockstep cycle INCLUDING the vehicle's CAN nodes answering; flight_cycle.devices: those nodes alone\n"
      "(replayed), to subtract. Run from a Release build; no test asserts on the figures.\n"
      "Output: a table (case, steps per batch, batches, median / p99 / max ns per step), then a legend per\n"
      "case (what it times, the closed-loop check figure, its checks); --json FILE writes the same figures.\n"
      "Exit status: 0 ok, 1 a row failed its check (replay mismatch, left DEPTH, fault, missing frame),\n"
      "2 bad input (one line naming the option, the value and the accepted range)."};
  std::string batches_text = "1000";
  std::string batch_size_text = "1000";
  std::string warmup_text = "20000";
  std::vector<std::string> filters;
  std::string json_path;
  bool list = false;
  app.add_option("--batches", batches_text,
                 "timed batches per case (default 1000)")
      ->type_name("N (1 to " + std::to_string(kMaxBatches) + ")");
  app.add_option("--batch-size", batch_size_text,
                 "consecutive steps per batch, at most the log ring's capacity (default 1000)")
      ->type_name("N (1 to " + std::to_string(kMaxBatchSize) + ")");
  app.add_option("--warmup", warmup_text,
                 "untimed closed-loop steps per case before the first batch (default 20000)")
      ->type_name("N (0 to " + std::to_string(kMaxWarmup) + ")");
  app.add_option("--case", filters,
                 "run only this case, or every case NAME.* (repeatable; --list shows the names)")
      ->type_name("NAME (see --list)");
  app.add_option("--json", json_path, "also write the figures to this file as one JSON object")->type_name("FILE");
  app.add_flag("--list", list, "print the case names (after a run, the legend says what each times), then exit");
  divepilot::app::cli::add_version_flag(app, "divepilot-bench");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // every other CLI11 error (its own exit codes) is exit 2
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--steps" || a.rfind("--steps=", 0) == 0) {
        std::fprintf(stderr, "divepilot-bench: --steps is gone: steps are timed in batches, use --batches N "
                             "--batch-size M (see --help)\n");
        return 2;
      }
    }
    std::fprintf(stderr, "divepilot-bench: %s (see --help)\n", one_line(e.what()).c_str());
    return 2;
  }

  Sizes z;
  std::vector<Case> cases = all_cases();
  std::FILE* json = nullptr;
  try {
    z.batches = parse_count("--batches", batches_text, 1, kMaxBatches);
    z.batch_size = parse_count("--batch-size", batch_size_text, 1, kMaxBatchSize);
    z.warmup = parse_count("--warmup", warmup_text, 0, kMaxWarmup);
    std::string names;
    for (const Case& c : cases) names += (names.empty() ? "" : ", ") + std::string(c.name);
    for (const std::string& f : filters) {
      if (std::none_of(cases.begin(), cases.end(), [&](const Case& c) { return selects(f, c.name); })) {
        throw BadInput{"--case '" + f + "' matches no case (accepted: " + names +
                       ", or a group: pipeline, autopilot, flight_cycle)"};
      }
    }
    if (!filters.empty()) {
      std::erase_if(cases, [&](const Case& c) {
        return std::none_of(filters.begin(), filters.end(), [&](const std::string& f) { return selects(f, c.name); });
      });
    }
    if (!json_path.empty() && !list) {
      json = std::fopen(json_path.c_str(), "w");
      if (json == nullptr) throw BadInput{"--json '" + json_path + "' cannot be opened for writing (accepted: a writable file path)"};
    }
  } catch (const BadInput& e) {
    std::fprintf(stderr, "divepilot-bench: %s\n", one_line(e.message).c_str());
    return 2;
  }

  if (list) {
    for (const Case& c : cases) std::printf("%s\n", c.name.c_str());
    return 0;
  }

  const double pair_ns = clock_pair_ns();
  std::printf("divepilot-bench: %ld batches x %ld consecutive steps per case, after %ld untimed warm-up steps\n",
              z.batches, z.batch_size, z.warmup);
  std::printf("per step = batch wall time / %ld (steady_clock read before and after each batch, nothing subtracted;\n"
              "a read pair costs %.1f ns, i.e. %.3f ns per step); median, p99, max over the batches\n",
              z.batch_size, pair_ns, pair_ns / static_cast<double>(z.batch_size));
#ifndef NDEBUG
  std::printf("WARNING: built without NDEBUG (not the release preset): the figures are not representative\n");
#endif
  std::printf("%-30s %12s %8s %15s %12s %12s\n", "case", "steps/batch", "batches", "median ns/step", "p99 ns/step",
              "max ns/step");
  std::fflush(stdout);
  std::vector<Row> rows;
  for (const Case& c : cases) {
    rows.push_back(c.run(z));
    const Row& r = rows.back();
    const Stats s = stats(r.per_step_ns);
    std::printf("%-30s %12ld %8zu %15.1f %12.1f %12.1f%s\n", r.name.c_str(), z.batch_size, r.per_step_ns.size(),
                s.median, s.p99, s.max, r.failed ? "  FAILED (see below)" : "");
    std::fflush(stdout);
  }
  std::printf("\n");
  bool failed = false;
  for (const Row& r : rows) {
    std::printf("%s: %s", r.name.c_str(), r.description.c_str());
    if (r.closed_loop_median_ns >= 0.0) {
      std::printf("; %s: median %.1f ns/step", r.closed_loop_what.c_str(), r.closed_loop_median_ns);
    }
    if (!r.notes.empty()) std::printf("; %s", r.notes.c_str());
    std::printf("\n");
    failed = failed || r.failed;
  }

  if (json != nullptr) {
    std::fprintf(json, "{\"tool\": \"divepilot-bench\", \"method\": %s, \"batches\": %ld, \"steps_per_batch\": %ld, "
                       "\"warmup_steps\": %ld, \"clock_read_pair_ns\": %.1f, \"ndebug\": %s, \"cases\": [",
                 json_string(kMethod).c_str(), z.batches, z.batch_size, z.warmup, pair_ns,
#ifdef NDEBUG
                 "true"
#else
                 "false"
#endif
    );
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      const Stats s = stats(r.per_step_ns);
      std::fprintf(json,
                   "%s{\"name\": %s, \"description\": %s, \"steps_per_batch\": %ld, \"batches\": %zu, "
                   "\"steps\": %ld, \"median_ns_per_step\": %.2f, \"p99_ns_per_step\": %.2f, \"max_ns_per_step\": %.2f, ",
                   i ? ", " : "", json_string(r.name).c_str(), json_string(r.description).c_str(), z.batch_size,
                   r.per_step_ns.size(), static_cast<long>(r.per_step_ns.size()) * z.batch_size, s.median, s.p99,
                   s.max);
      if (r.closed_loop_median_ns >= 0.0) {
        std::fprintf(json, "\"closed_loop_median_ns_per_step\": %.2f, ", r.closed_loop_median_ns);
      } else {
        std::fprintf(json, "\"closed_loop_median_ns_per_step\": null, ");
      }
      std::fprintf(json, "\"notes\": %s, \"failed\": %s}", json_string(r.notes).c_str(), r.failed ? "true" : "false");
    }
    std::fprintf(json, "]}\n");
    const bool write_failed = std::ferror(json) != 0;
    if (std::fclose(json) != 0 || write_failed) {
      std::fprintf(stderr, "divepilot-bench: --json '%s': writing failed\n", json_path.c_str());
      return 1;
    }
  }
  if (failed) {
    std::fprintf(stderr, "divepilot-bench: a row failed its check (see the notes above)\n");
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "divepilot-bench: %s\n", e.what());
    return 1;
  }
}
