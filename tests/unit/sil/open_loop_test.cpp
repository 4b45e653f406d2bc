#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "physics/open_loop.hpp"
#include "physics/scenario.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

std::string fly_csv(const Scenario& s, double seconds) {
  Simulation sim(s);
  std::ostringstream out;
  (void)run_open_loop(sim, Commands{0.02, 1500.0}, seconds, out);
  return out.str();
}

}  // namespace

TEST_GROUP(OpenLoop){};

// Waves, current variation, 30 % random perturbation and every sensor's noise all draw from the
// scenario seed: the same seed gives the same bytes, another seed different ones.
TEST(OpenLoop, SameScenarioAndSeedGiveABitIdenticalCsv) {
  const Scenario s = load_scenario(sil_path("scenarios/waves-remus100.toml"));
  const std::string a = fly_csv(s, 20.0);
  const std::string b = fly_csv(load_scenario(sil_path("scenarios/waves-remus100.toml")), 20.0);
  LONGS_EQUAL(1002, std::count(a.begin(), a.end(), '\n'));  // header + t = 0 + 1000 steps
  CHECK(a == b);
  Scenario other = s;
  other.seed = s.seed + 1;
  other.waves.seed = derived_seed(other.seed, 1);
  CHECK(fly_csv(other, 20.0) != a);
}

// Open loop in calm water at trim: a positive (trailing-edge-down in Prestero's sign) plane
// pitches the nose down and the vehicle dives; the CSV carries the truth and sensor columns.
TEST(OpenLoop, PositivePlaneDives) {
  Scenario s = load_scenario(sil_path("scenarios/open-loop-remus100.toml"));
  Simulation sim(s);
  for (int k = 0; k < 250; ++k) sim.step(Commands{0.05, 1500.0});
  CHECK(sim.state()[state_index::theta] < -0.05);
  CHECK(sim.state()[state_index::z] > 10.2);
  DOUBLES_EQUAL(5.0, sim.time_s(), 1e-12);
  DOUBLES_EQUAL(0.05, sim.plane_rad(), 1e-9);
  CHECK(sim.sensors().depth().reading().valid);
  DOUBLES_EQUAL(sim.state()[state_index::z], sim.sensors().depth().reading().value, 0.1);
  std::ostringstream out;
  write_csv_header(out);
  CHECK(out.str().find("t_s,u_m_s,w_m_s,q_rad_s,x_m,z_m,theta_rad,plane_rad,rpm") == 0);
}

// Sub-stepping converges: 4 and 16 RK4 sub-steps per 20 ms agree to 1e-5 m in depth over 20 s
// (measured 2e-6 m over a 2.2 m dive; the actuators' mid-sub-step average is second order, so it,
// not RK4, sets the convergence rate).
TEST(OpenLoop, SubStepsConverge) {
  Scenario s = load_scenario(sil_path("scenarios/open-loop-remus100.toml"));
  Scenario fine = s;
  fine.substeps = 16;
  Simulation a(s), b(fine);
  for (int k = 0; k < 1000; ++k) {
    a.step(Commands{0.02, 1500.0});
    b.step(Commands{0.02, 1500.0});
  }
  const double diff = std::abs(b.state()[state_index::z] - a.state()[state_index::z]);
  CHECK_TEXT(diff < 1e-5, std::to_string(diff).c_str());
}

// Cristi1990's linear model in a scenario: constant plane gives the closed-form steady pitch b·δ/a2
// and stays finite with waves present (which load only hulled models).
TEST(OpenLoop, LinearScenarioFliesTheLinearModel) {
  Scenario s = load_scenario(sil_path("scenarios/open-loop-cristi1990-linear.toml"));
  DOUBLES_EQUAL(1.8288, s.initial_state[state_index::u], 0.0);
  Simulation sim(s);
  for (int k = 0; k < 20000; ++k) sim.step(Commands{0.01, 0.0});  // 400 s
  DOUBLES_EQUAL(-0.035 / 0.03 * 0.01, sim.state()[state_index::theta], 1e-7);
  CHECK(std::isfinite(sim.state()[state_index::z]));
  CHECK(sim.state()[state_index::z] > 30.0);
}
