// The law table (autopilot/law_table.hpp) and ControlLaw: every law named once, found by name,
// designed by its factory and flown through the whole core; the fallback role.
#include <cmath>
#include <set>
#include <string>

#include "autopilot/control_law.hpp"
#include "autopilot/law_table.hpp"
#include "autopilot_bench.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using autopilot::kLaws;
using autopilot::Law;

namespace {

// REMUS 100's design model at 1.5463 m/s, in metres, with the PID gains the REMUS configurations
// ship (sil/scenarios/remus100-default.autopilot.toml, where their design is shown).
autopilot::AutopilotConfig remus_config(Law law) {
  autopilot::AutopilotConfig c = test::cristi1990_config();
  c.model = model::DivePlaneModel{0.36975, 0.70353, -1.75094, 1.5463};
  c.params<control::SmcLaw>().poles = {0.0, -0.2, -0.22};
  c.params<control::SmcLaw>().gains = control::SlidingModeGains{0.5, 0.3, 0.2618};
  c.observer_poles = {-2.0, -2.2, -2.4};
  c.params<control::PidCascadeLaw>().depth = {0.2587, 0.0259, 0.0};
  c.params<control::PidCascadeLaw>().pitch = {0.8832, 0.13, 1.1595};
  c.heave_pitch_model = test::remus100_jacobian_154();  // for the laws of the redefined output,
  c.guidance.enabled = true;                            // which need the reference shaped
  c.law = law;
  return c;
}

}  // namespace

TEST_GROUP(LawTable){};

TEST(LawTable, EveryLawHasOneNameADescriptionASectionAndAFactory) {
  std::set<std::string> names;
  std::set<int> ids;
  for (const auto& e : kLaws) {
    CHECK_TEXT(names.insert(std::string(e.name)).second, std::string(e.name).c_str());
    CHECK(ids.insert(static_cast<int>(e.id)).second);
    CHECK(!e.description.empty());
    CHECK(!e.config_section.empty());
    CHECK(e.make != nullptr);
    CHECK(autopilot::find_law(e.name) == &e);
    STRCMP_EQUAL(std::string(e.name).c_str(), autopilot::to_string(e.id));
  }
  CHECK(autopilot::find_law("pid") == nullptr);
  CHECK(autopilot::find_law("") == nullptr);
  LONGS_EQUAL(8, static_cast<long>(kLaws.size()));
}

TEST(LawTable, AnEmptyLawCommandsNothing) {
  autopilot::ControlLaw l;
  CHECK(!l.designed());
  DOUBLES_EQUAL(0.0, l.step(control::LawInput{}), 0.0);
  DOUBLES_EQUAL(0.0, l.diagnostic(), 0.0);
}

// Each factory designs its law; the same depth error gives a finite plane command of the
// nose-down sign (the vehicle is above its target: z - zd < 0).
TEST(LawTable, EveryFactoryDesignsALawThatAsksNoseDownWhenTooShallow) {
  for (const auto& e : kLaws) {
    const autopilot::AutopilotConfig c = remus_config(e.id);
    autopilot::ControlLaw l;
    CHECK_TEXT(e.make(c, l).ok(), std::string(e.name).c_str());
    CHECK(l.designed());
    control::LawInput in;
    in.error = model::StateVector{0.0, 0.0, -2.0};
    in.measured = model::StateVector{0.0, 0.0, 8.0};
    in.heave_pitch_state << 0.0, 0.0, 0.0, 8.0;  // level at 8 m, at rest
    in.reference.z_m = 10.0;
    const double delta = l.step(in);
    CHECK_TEXT(std::isfinite(delta), std::string(e.name).c_str());
    // b < 0: nose down (q' < 0) needs b delta < 0, so delta > 0.
    CHECK_TEXT(delta > 0.0, (std::string(e.name) + " " + std::to_string(delta)).c_str());
  }
}

// The PID cascade through the whole core (health, modes, guidance, actuator model) on REMUS's
// linear model: a 5 m step settles and holds, with the overshoot of its outer PI.
TEST(LawTable, ThePidCascadeFliesADepthStepThroughTheCore) {
  autopilot::AutopilotConfig c = remus_config(autopilot::law_id<control::PidCascadeLaw>);
  c.start.depth_setpoint_m = 15.0;
  c.guidance.enabled = true;
  c.guidance.max_depth_rate_m_s = 0.3;
  autopilot::Autopilot ap;
  CHECK(ap.init(c).ok());
  test::LinearPlant p{c.model};
  p.x(2) = 10.0;
  autopilot::Outputs out{};
  double deepest = 0.0;
  for (int k = 0; k < 6000; ++k) {  // 120 s
    out = ap.step(test::sense(p, c, k * test::kPeriod, static_cast<std::uint32_t>(k), true, k > 0 ? &out : nullptr));
    p.step(out.plane_cmd_rad, test::kPeriod);
    deepest = std::fmax(deepest, p.x(2));
  }
  CHECK(out.mode == autopilot::Mode::depth);
  DOUBLES_EQUAL(15.0, p.x(2), 0.01);
  // Measured 3.4 %: the outer PI's zero overshoots the end of the 0.3 m/s ramp (a baseline, untuned).
  CHECK_TEXT(deepest < 15.0 + 0.2, ("deepest " + std::to_string(deepest)).c_str());
  // The diagnostic is the pitch set point offset, back to ~0 once level at depth.
  DOUBLES_EQUAL(0.0, out.law_diagnostic, 0.01);
}

// The fallback is a role: any law of the table may fill it, and its design is checked at init
// whatever the law flown (a fallback that cannot be designed stops the start, not the mission).
TEST(LawTable, TheFallbackRoleTakesAnyLawAndIsDesignedAtInit) {
  autopilot::AutopilotConfig c = remus_config(autopilot::law_id<control::SmcLaw>);
  c.fallback_law = autopilot::law_id<control::PidCascadeLaw>;
  autopilot::Autopilot ap;
  CHECK(ap.init(c).ok());
  autopilot::AutopilotConfig bad = remus_config(autopilot::law_id<control::SmcLaw>);
  bad.fallback_law = autopilot::law_id<control::AdaptiveSmcLaw>;
  bad.params<control::AdaptiveSmcLaw>().poles = {0.5, -0.25, -0.27};  // lambda must be negative: the fallback's design fails
  autopilot::Autopilot ap2;
  CHECK(!ap2.init(bad).ok());
}
