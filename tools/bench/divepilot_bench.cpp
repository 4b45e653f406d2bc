// divepilot-bench: nanoseconds per step of each control law and of the default pipeline.
// Own harness (not Google Benchmark) because the cycle budget is about the tail, not the mean:
// every step is timed on its own with steady_clock after a warm-up, and the report gives the
// median, p99, p99.9 and max, the timer overhead (median of an empty timed region, already
// subtracted) and the number of steps measured. The plant advance between steps is not timed.
// Run it from a Release build on an otherwise idle machine; the figures are for the report, no
// test asserts on them.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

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

struct Stats {
  double median, p99, p999, max;
};

Stats percentiles(std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) { return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))]; };
  return {at(0.5), at(0.99), at(0.999), ns.back()};
}

volatile double g_sink = 0.0;

// Times `step` (returns the plane angle) `steps` times after `warmup`; `advance` moves the plant.
template <class Step, class Advance>
Stats measure(long warmup, long steps, double overhead, Step&& step, Advance&& advance) {
  std::vector<double> ns(static_cast<std::size_t>(steps));
  for (long k = 0; k < warmup; ++k) advance(step(k), k);
  for (long k = 0; k < steps; ++k) {
    const auto t0 = Clock::now();
    const double u = step(warmup + k);
    const auto t1 = Clock::now();
    g_sink = u;
    ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(t1 - t0).count() - overhead;
    advance(u, warmup + k);
  }
  return percentiles(ns);
}

double timer_overhead(long n) {
  std::vector<double> ns(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  return percentiles(ns).median;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"divepilot-bench: ns per step of each dive-plane law and of the default pipeline\n"
               "(observer + RLS/self-tuning SMC + stern-plane servo model); median, p99, p99.9, max."};
  long steps = 1000000;
  long warmup = 20000;
  bool json = false;
  app.add_option("--steps", steps, "timed steps per case (>= 1000)")->check(CLI::Range(1000L, 100000000L));
  app.add_option("--warmup", warmup, "untimed warm-up steps per case")->check(CLI::Range(0L, 100000000L));
  app.add_flag("--json", json, "one JSON object instead of the table");
  CLI11_PARSE(app, argc, argv);

  const double overhead = timer_overhead(100000);
  struct Row {
    std::string name;
    Stats s;
  };
  std::vector<Row> rows;

  {
    SlidingModeDesign d;
    (void)design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d);
    SlidingModeController smc(d, {4.0, 0.4, 0.4});
    Plant p = make_plant();
    rows.push_back({"smc", measure(warmup, steps, overhead, [&](long) { return smc.step(p.x - kRef); },
                                   [&](double u, long) { p.step(u); })});
  }
  {
    ObserverDesign od;
    (void)design_observer(kNominal, MeasuredChannels{}, {-6.57, -6.85, -7.13}, kPeriod, od);
    LuenbergerObserver obs(od);
    Plant p = make_plant();
    double u = 0.0;
    std::uint32_t s = 5;
    rows.push_back({"observer", measure(warmup, steps, overhead,
                                        [&](long) { return obs.update(model::StateVector(0, 0, p.x(2)), u)(0); },
                                        [&](double, long k) { u = prbs(s, k); p.step(u); })});
  }
  {
    AdaptiveSmcDesign d;
    (void)design_adaptive_smc(kNominal, {-0.5, -0.25, -0.27}, d);
    AdaptiveSmcGains g;
    g.k_lower = d.k_nominal.array() - 10.0;
    g.k_upper = d.k_nominal.array() + 10.0;
    AdaptiveSlidingModeController asmc(d, g, kPeriod);
    Plant p = make_plant();
    rows.push_back({"adaptive_smc", measure(warmup, steps, overhead, [&](long) { return asmc.step(p.x - kRef); },
                                            [&](double u, long) { p.step(u); })});
  }
  {
    core::Rls<4> rls(core::RlsConfig<4>{});
    std::uint32_t s = 9;
    rows.push_back({"rls_update", measure(warmup, steps, overhead,
                                          [&](long k) {
                                            const core::Rls<4>::Vec phi(prbs(s, k), 0.3, 0.1, -0.2);
                                            rls.update(phi, 0.25);
                                            return rls.estimate()(0);
                                          },
                                          [](double, long) {})});
  }
  SelfTuningConfig c;
  c.rls.initial_covariance = 1e8;
  c.rls.trace_ceiling = 1e9;
  c.rls.excitation_threshold = 1e-9;
  c.rls.lower = core::Rls<4>::Vec(0.0, -1.0, -1.0, -1.0);
  c.rls.upper = core::Rls<4>::Vec(2.0, 0.0, 1.0, 1.0);
  (void)model::continuous_to_arx(kNominal, kPeriod * c.decimation, c.initial);
  c.min_samples = 40;
  c.residual_ms_max = 1e-6;
  int redesigns_self_tuning = 0, redesigns_pipeline = 0;
  {
    SlidingModeDesign d;
    (void)design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d);
    SelfTuningSmc st(d, {4.0, 0.4, 0.4}, c);
    Plant p = make_plant();
    double u = 0.0;
    std::uint32_t s = 11;
    rows.push_back({"self_tuning_smc (PRBS-excited, re-designs)",
                    measure(warmup, steps, overhead, [&](long) { return st.step(p.x - kRef, p.x(0), u); },
                            [&](double, long k) { u = prbs(s, k); p.step(u); })});
    redesigns_self_tuning = st.redesigns();
  }
  // The default pipeline identifies at T_id = 0.5 s (decimation 25): 1 cycle in 25 carries the
  // RLS update and the re-design, which is what p99 shows. The decimation-1 variant runs RLS and
  // the re-design in every cycle (the worst case of the same code).
  auto pipeline = [&](int decimation, const char* name) {
    SelfTuningConfig cp = c;
    cp.decimation = decimation;
    (void)model::continuous_to_arx(kNominal, kPeriod * decimation, cp.initial);
    cp.min_samples = 40 * 25 / decimation;
    SlidingModeDesign d;
    (void)design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d);
    SelfTuningSmc st(d, {4.0, 0.4, 0.4}, cp);
    MeasuredChannels ch;
    ch.pitch = true;
    ObserverDesign od;
    (void)design_observer(kNominal, ch, {-4.5, -4.75, -4.95}, kPeriod, od);
    LuenbergerObserver obs(od);
    SternPlaneServo servo({0.4, 0.35, 0.1, 1.0, 0.0}, kPeriod);
    Plant p = make_plant();
    double applied = 0.0;
    std::uint32_t s = 13;
    // Setpoint toggles 100 ft <-> 0 ft every 200 s so the loop keeps manoeuvring.
    rows.push_back({name, measure(warmup, steps, overhead,
                                  [&](long k) {
                                    const model::StateVector ref(0.0, 0.0, ((k / 10000) % 2) ? 0.0 : 100.0);
                                    const model::StateVector& xh = obs.update(p.x, applied);
                                    applied = servo.step(st.step(xh - ref, p.x(0), applied));
                                    return applied;
                                  },
                                  [&](double u, long k) { p.step(u + 0.01 * prbs(s, k)); })});
    return st.redesigns();
  };
  redesigns_pipeline = pipeline(25, "pipeline: observer + RLS/self-tuning + SMC + servo model");
  const int redesigns_pipeline_every_cycle =
      pipeline(1, "pipeline, RLS + re-design every cycle (decimation 1)");

  if (json) {
    std::printf("{\"steps_per_case\": %ld, \"warmup\": %ld, \"timer_overhead_ns\": %.1f, \"cases\": [", steps, warmup,
                overhead);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::printf("%s{\"name\": \"%s\", \"median_ns\": %.1f, \"p99_ns\": %.1f, \"p999_ns\": %.1f, \"max_ns\": %.1f}",
                  i ? ", " : "", rows[i].name.c_str(), rows[i].s.median, rows[i].s.p99, rows[i].s.p999, rows[i].s.max);
    }
    std::printf("], \"redesigns\": {\"self_tuning\": %d, \"pipeline\": %d, \"pipeline_decimation_1\": %d}}\n",
                redesigns_self_tuning, redesigns_pipeline, redesigns_pipeline_every_cycle);
  } else {
    std::printf("divepilot-bench: %ld timed steps per case after %ld warm-up steps; timer overhead %.1f ns "
                "(subtracted)\n", steps, warmup, overhead);
    std::printf("%-58s %10s %10s %10s %10s\n", "case", "median ns", "p99 ns", "p99.9 ns", "max ns");
    for (const auto& r : rows) {
      std::printf("%-58s %10.1f %10.1f %10.1f %10.1f\n", r.name.c_str(), r.s.median, r.s.p99, r.s.p999, r.s.max);
    }
    std::printf("on-line re-designs during warm-up + timed runs: self-tuning case %d, pipeline %d, "
                "pipeline decimation 1: %d\n", redesigns_self_tuning, redesigns_pipeline,
                redesigns_pipeline_every_cycle);
  }
  return 0;
}
