// The output redefinition (control/nmp/output_redefinition.hpp) on the simulator's own REMUS 100
// Jacobian at 1.54 m/s: the firmware's zeros agree with the linearisation's (sil/physics/
// linearise.hpp, an independent polynomial route), at neutral ballast (+6.75 and -1.97 1/s, the
// figures issue 15 starts from) and with the vehicle file's 308 N (+7.13 and -2.32).
#include "control/nmp/output_redefinition.hpp"
#include "physics/linearise.hpp"
#include "physics/remus100_vehicle.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

void check_zeros(const Remus100Parameters& p, double unstable, double stable) {
  const Linearisation lin = linearise(Remus100Vehicle(p), 1.54);
  model::HeavePitchModel m;
  m.a = lin.model.A;
  m.b = lin.model.b;
  control::OutputRedefinition r;
  const core::DesignStatus st = control::redefine_depth_output(m, r);
  CHECK_TEXT(st.ok(), st.message);
  DOUBLES_EQUAL(unstable, r.unstable_zero, 0.01);
  DOUBLES_EQUAL(stable, r.stable_zero, 0.01);
  // The two routes to the zeros agree to rounding.
  DOUBLES_EQUAL(lin.depth_zeros.back().real(), r.unstable_zero, 1e-9);
  DOUBLES_EQUAL(lin.depth_zeros.front().real(), r.stable_zero, 1e-9);
}

}  // namespace

TEST_GROUP(OutputRedefinitionOnRemus){};

TEST(OutputRedefinitionOnRemus, NeutralBallast) { check_zeros(neutral_remus100(), 6.75, -1.97); }

TEST(OutputRedefinitionOnRemus, TheVehicleFilesBuoyancy) { check_zeros(shipped_remus100(), 7.13, -2.32); }
