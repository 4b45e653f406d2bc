// Cost of one simulator control step (RK4 sub-steps, waves, current, all sensors) and the
// real-time factor it allows at the scenario's control rate. Also counts heap allocations inside
// the timed loop (must be 0: the step allocates nothing).

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include <benchmark/benchmark.h>

#include "physics/scenario.hpp"
#include "physics/simulation.hpp"

namespace {

std::atomic<long> g_allocations{0};

}  // namespace

// GCC 12 flags free() on memory from a replaced operator new as mismatched once both are inlined
// into one function; here they are a matched malloc/free pair by construction.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using divepilot::sil::Commands;
using divepilot::sil::Scenario;
using divepilot::sil::Simulation;
using divepilot::sil::WaveConfig;

Scenario scenario(const char* file) { return divepilot::sil::load_scenario(std::string(DIVEPILOT_SIL_SCENARIOS_DIR) + "/" + file); }

void run(benchmark::State& state, const Scenario& s) {
  Simulation sim(s);
  const Commands cmd{0.02, 1500.0};
  const long before = g_allocations.load();
  for (auto _ : state) {
    sim.step(cmd);
    benchmark::DoNotOptimize(sim.state().data());
  }
  const long allocations = g_allocations.load() - before;
  state.counters["allocs_per_step"] = benchmark::Counter(static_cast<double>(allocations) / static_cast<double>(state.iterations()));
  // Simulated seconds per wall second: the rate counter divides by the measured time.
  state.counters["real_time_factor"] = benchmark::Counter(static_cast<double>(state.iterations()) * sim.control_period_s(),
                                                          benchmark::Counter::kIsRate);
}

// The case the 2 us step target is set for: remus100, Pierson-Moskowitz waves with 30
// components, 4 RK4 sub-steps per 20 ms, Gauss-Markov current, all sensors.
void BM_Remus100WavesAllSensors(benchmark::State& state) { run(state, scenario("waves-remus100.toml")); }

void BM_Remus100Calm(benchmark::State& state) {
  Scenario s = scenario("waves-remus100.toml");
  s.waves.kind = WaveConfig::Kind::none;
  run(state, s);
}

void BM_Remus100WavesSubsteps(benchmark::State& state) {
  Scenario s = scenario("waves-remus100.toml");
  s.substeps = static_cast<int>(state.range(0));
  run(state, s);
}

}  // namespace

BENCHMARK(BM_Remus100WavesAllSensors);
BENCHMARK(BM_Remus100Calm);
BENCHMARK(BM_Remus100WavesSubsteps)->Arg(1)->Arg(2)->Arg(8)->Arg(16);
BENCHMARK_MAIN();
