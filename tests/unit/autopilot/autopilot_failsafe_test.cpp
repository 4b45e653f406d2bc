// Failsafes and the mission in closed loop: the core flown against Cristi1990's linear model
// (autopilot_bench.hpp) while a device fails, with the cycle of each reaction and the vehicle's
// response checked.
#include <cmath>
#include <cstdio>

#include "autopilot/autopilot.hpp"
#include "autopilot_bench.hpp"
#include "cycle/fault_id.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using autopilot::Autopilot;
using autopilot::AutopilotConfig;
using autopilot::Inputs;
using autopilot::Mode;
using autopilot::Outputs;
using autopilot::TransitionCause;
using safety::bit;
using safety::FaultId;
using test::kPeriod;
using test::LinearPlant;
using test::cristi1990_config;
using test::sense;

namespace {

// Flies `cycles` cycles; `tamper(k, in)` edits the sensed inputs (a failing device), `watch(k,
// out, plant)` records what the test checks.
template <class Tamper, class Watch>
Outputs fly(Autopilot& ap, LinearPlant& p, const AutopilotConfig& c, int cycles, Tamper&& tamper, Watch&& watch) {
  Outputs out;
  for (int k = 0; k < cycles; ++k) {
    Inputs in = sense(p, c, k * kPeriod, static_cast<std::uint32_t>(k), true, &out);
    tamper(k, in);
    out = ap.step(in);
    watch(k, out, p);
    p.step(out.plane_cmd_rad, kPeriod);
  }
  return out;
}

}  // namespace

TEST_GROUP(AutopilotFailsafe){};

// The pressure sensor stops at t = 20 s while the vehicle holds 20 m: its last frame is cycle
// 999, stale from cycle 1005 (0.12 s > sensor_stale_s 0.1 s), raised and ABORT on cycle 1006 (raise
// count 2). ABORT flies the law at the 15 deg rise pitch from the gyro: the vehicle rises.
TEST(AutopilotFailsafe, DepthSensorStaleAbortsAndTheVehicleRises) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 20.0;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 20.0;
  int abort_cycle = -1;
  double depth_at_abort = 0.0;
  double last_pressure_stamp = -1.0;
  Outputs at_abort;
  double depth_every_10s[6] = {};
  const Outputs out = fly(
      ap, p, c, 1000 + 60 * 50,
      [&](int k, Inputs& in) {
        if (k < 1000) {
          last_pressure_stamp = in.pressure.stamp_s;
        } else {
          in.pressure.stamp_s = last_pressure_stamp;  // the driver keeps the last good frame
        }
      },
      [&](int k, const Outputs& o, const LinearPlant& plant) {
        if (o.mode == Mode::abort && abort_cycle < 0) {
          abort_cycle = k;
          depth_at_abort = plant.x(2);
          at_abort = o;
        }
        if (abort_cycle >= 0 && (k - abort_cycle) % 500 == 0 && (k - abort_cycle) / 500 < 6) {
          depth_every_10s[(k - abort_cycle) / 500] = plant.x(2);
        }
      });
  LONGS_EQUAL(1006, abort_cycle);
  for (int i = 1; i < 6; ++i) CHECK(depth_every_10s[i] < depth_every_10s[i - 1]);  // rising throughout
  CHECK(at_abort.previous_mode == Mode::depth);
  CHECK(at_abort.cause == TransitionCause::fault);
  CHECK(at_abort.cause_fault == FaultId::depth_stale);
  CHECK((at_abort.faults_raised & bit(FaultId::depth_stale)) != 0U);
  CHECK(at_abort.plane_cmd_rad < 0.0);  // nose up: b < 0
  DOUBLES_EQUAL(500.0, at_abort.thruster_cmd_rpm, 0.0);  // abort.rpm absent: the cruise rpm
  // 60 s later: pitched up (the boundary layer leaves the SMC 13.2 deg short of the 15 deg set
  // point against the hydrostatic restoring moment) and rising at about U0 sin(theta).
  CHECK(out.mode == Mode::abort);
  CHECK(p.x(1) > 12.0 * M_PI / 180.0 && p.x(1) < 15.0 * M_PI / 180.0);
  std::printf("\n  depth stale: %.2f m at the abort, %.2f m 60 s later", depth_at_abort, p.x(2));
  CHECK(p.x(2) < depth_at_abort - 15.0);
}

// Gyro lost at t = 10 s, halfway down a 20 -> 30 m dive, with an observer configured on q, theta
// and z and a plant whose plane is 30 % more effective than the design model. The gyro's last
// frame is cycle 499: attitude_stale is raised, and DEGRADED announced, on cycle 506. The law
// then flies on the depth-only twin of the observer (same poles), whose depth estimate still
// converges and which holds the depth: within 0.05 m from t = 150 s on.
TEST(AutopilotFailsafe, GyroLostDegradesAndTheDepthIsStillHeld) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 30.0;
  c.measured = control::MeasuredChannels{true, true, true, model::StateVector(1.0, 1.0, 1.0)};
  c.observer_poles = {-0.6, -0.65, -0.7};
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.m.b *= 1.3;
  p.x(2) = 20.0;
  int degraded_at = -1;
  double last_stamp = -1.0;
  double worst_after_150s = 0.0;
  double worst_estimate_after_150s = 0.0;
  double peak = 0.0;
  const Outputs out = fly(
      ap, p, c, 300 * 50,
      [&](int k, Inputs& in) {
        if (k < 500) {
          last_stamp = in.attitude.stamp_s;
        } else {
          in.attitude.stamp_s = last_stamp;
        }
      },
      [&](int k, const Outputs& o, const LinearPlant& plant) {
        if (o.degraded && degraded_at < 0) degraded_at = k;
        if (k >= 506) {
          CHECK(o.degraded);
          CHECK(o.mode == Mode::depth);
        }
        peak = std::fmax(peak, plant.x(2));
        if (k >= 150 * 50) {
          worst_after_150s = std::fmax(worst_after_150s, std::fabs(plant.x(2) - 30.0));
          worst_estimate_after_150s = std::fmax(worst_estimate_after_150s, std::fabs(o.est_depth_m - plant.x(2)));
        }
      });
  LONGS_EQUAL(506, degraded_at);
  CHECK((out.faults & bit(FaultId::attitude_stale)) != 0U);
  std::printf("\n  gyro lost: peak %.3f m, worst |z - 30| after 150 s %.4f m, worst estimate error %.2e m", peak,
              worst_after_150s, worst_estimate_after_150s);
  CHECK(worst_after_150s < 0.05);
  CHECK(worst_estimate_after_150s < 0.01);
  CHECK(peak < 30.0 * 1.05);
}

// Without the depth-only twin the same run would leave the observer open loop (a NaN in a
// measured channel skips its whole correction); the twin is there and runs while the gyro is out.
TEST(AutopilotFailsafe, TheObserverSwitchesToItsDepthOnlyTwinAndBack) {
  autopilot::ObserverBank bank;
  const model::DivePlaneModel m{0.7, 0.03, -0.035, 6.0 * test::kFoot};
  CHECK(bank.init(m, control::MeasuredChannels{true, true, true, model::StateVector(1, 1, 1)}, {-1.0, -1.1, -1.2}, kPeriod).ok());
  CHECK(bank.has_depth_only_twin());
  const double nan = std::nan("");
  (void)bank.update(model::StateVector(0.0, 0.0, 10.0), 0.0, true);
  CHECK(!bank.on_depth_only());
  (void)bank.update(model::StateVector(nan, nan, 10.0), 0.0, false);
  CHECK(bank.on_depth_only());
  for (int k = 0; k < 2000; ++k) (void)bank.update(model::StateVector(nan, nan, 12.0), 0.0, false);
  DOUBLES_EQUAL(12.0, bank.estimate()(model::kDepth), 1e-6);  // corrected from depth alone
  (void)bank.update(model::StateVector(0.0, 0.0, 12.0), 0.0, true);
  CHECK(!bank.on_depth_only());
  DOUBLES_EQUAL(12.0, bank.estimate()(model::kDepth), 1e-6);  // handed back without a jump
  autopilot::ObserverBank depth_only;
  CHECK(depth_only.init(m, control::MeasuredChannels{}, {-1.0, -1.1, -1.2}, kPeriod).ok());
  CHECK(!depth_only.has_depth_only_twin());  // already depth-only
}

// A set point of 50 m against max_depth 30 m with no set-point margin: clipped to 30 m
// (setpoint_clipped), and the dive towards it is predicted to cross 30 m within the 5 s horizon
// (z + max(dz/dt, 0) 5 s): ABORT before the vehicle gets there. The vehicle never goes deeper
// than the limit.
TEST(AutopilotFailsafe, MaxDepthPredictedAbortsBeforeTheLimit) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.envelope.max_depth_m = 30.0;
  c.envelope.setpoint_margin_m = 0.0;
  c.start.depth_setpoint_m = 50.0;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 5.0;
  int abort_cycle = -1;
  double depth_at_abort = 0.0;
  double rate_at_abort = 0.0;
  double peak = 0.0;
  bool clipped_seen = false;
  Outputs at_abort;
  (void)fly(
      ap, p, c, 200 * 50, [](int, Inputs&) {},
      [&](int k, const Outputs& o, const LinearPlant& plant) {
        clipped_seen = clipped_seen || (o.faults & bit(FaultId::setpoint_clipped)) != 0U;
        if (o.mode == Mode::abort && abort_cycle < 0) {
          abort_cycle = k;
          depth_at_abort = plant.x(2);
          rate_at_abort = o.depth_rate_m_s;
          at_abort = o;
        }
        if (o.mode != Mode::abort) DOUBLES_EQUAL(30.0, o.depth_setpoint_m, 0.0);
        DOUBLES_EQUAL(30.0, o.max_depth_limit_m, 0.0);
        peak = std::fmax(peak, plant.x(2));
      });
  CHECK(clipped_seen);
  CHECK(abort_cycle > 0);
  CHECK(at_abort.cause == TransitionCause::fault && at_abort.cause_fault == FaultId::max_depth);
  std::printf("\n  max depth: ABORT at cycle %d, %.2f m, %.3f m/s; peak %.3f m", abort_cycle, depth_at_abort,
              rate_at_abort, peak);
  // The prediction fired: the depth plus 5 s of its rate reached the limit while the vehicle
  // itself was still above it.
  CHECK(depth_at_abort < 30.0);
  CHECK(depth_at_abort + 5.0 * rate_at_abort >= 30.0 - 0.05);
  CHECK(peak < 30.0);
}

// The same request with the default 2 m set-point margin: clipped to 28 m, which the vehicle
// holds without a max_depth fault (the prediction sees the approach slow down in time).
TEST(AutopilotFailsafe, TheSetpointMarginKeepsTheDeepestLegFromAbortingItself) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.envelope.max_depth_m = 30.0;
  c.start.depth_setpoint_m = 50.0;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 5.0;
  double peak = 0.0;
  bool max_depth_seen = false;
  Mode last = Mode::boot;
  (void)fly(
      ap, p, c, 300 * 50, [](int, Inputs&) {},
      [&](int, const Outputs& o, const LinearPlant& plant) {
        max_depth_seen = max_depth_seen || (o.faults & bit(FaultId::max_depth)) != 0U;
        if (o.mode == Mode::depth) DOUBLES_EQUAL(28.0, o.depth_setpoint_m, 0.0);
        peak = std::fmax(peak, plant.x(2));
        last = o.mode;
      });
  CHECK(!max_depth_seen);
  CHECK(last == Mode::depth);
  DOUBLES_EQUAL(28.0, p.x(2), 0.05);
  CHECK(peak < 30.0);
}

// The thruster stops answering to its command at t = 10 s (shaft at 0 rpm while the model
// expects 500): bad from cycle 500, raised after thruster_lost_s = 1 s = 50 bad cycles, i.e. on
// cycle 549; ABORT by buoyancy: thrust 0 from that cycle on, although a shaft commanded to 0
// no longer looks lost to the monitor (the fault clears 1 s later; the thrust stays 0).
TEST(AutopilotFailsafe, ThrusterLostAbortsWithoutThrust) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 20.0;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 20.0;
  int abort_cycle = -1;
  (void)fly(
      ap, p, c, 1500, [](int k, Inputs& in) { if (k >= 500) in.thruster.speed_rpm = 0.0; },
      [&](int k, const Outputs& o, const LinearPlant&) {
        if (o.mode == Mode::abort && abort_cycle < 0) {
          abort_cycle = k;
          CHECK(o.cause_fault == FaultId::thruster_lost);
        }
        if (abort_cycle >= 0) DOUBLES_EQUAL(0.0, o.thruster_cmd_rpm, 0.0);
      });
  LONGS_EQUAL(549, abort_cycle);
}

// Gyro and pressure sensor both gone: neither the law nor the observer has anything to close a
// loop on, so ABORT holds the fallback plane, 10 deg nose up: -0.1745 rad with b < 0.
TEST(AutopilotFailsafe, NeitherGyroNorDepthHoldsTheFallbackPlaneNoseUp) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 20.0;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 20.0;
  Outputs last;
  last = fly(
      ap, p, c, 600,
      [](int k, Inputs& in) {
        if (k >= 500) {
          in.pressure.stamp_s = 499 * kPeriod;
          in.attitude.stamp_s = 499 * kPeriod;
        }
      },
      [](int, const Outputs&, const LinearPlant&) {});
  CHECK(last.mode == Mode::abort);
  DOUBLES_EQUAL(-10.0 * M_PI / 180.0, last.plane_cmd_rad, 1e-12);
}

// Seabed at 32 m, the mission computer asks for 31 m: the ceiling z + altitude - min_altitude -
// margin = 32 - 3 - 0.5 = 28.5 m is the set point in force (clipped and flagged), and the
// vehicle settles there, never closer to the bottom than 3 m.
TEST(AutopilotFailsafe, MinAltitudeCeilingKeepsTheVehicleOffTheSeabed) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 10.0;
  double peak = 0.0;
  const Outputs out = fly(
      ap, p, c, 300 * 50,
      [&](int k, Inputs& in) {
        in.setpoint = {31.0, 0.0, 1.8, k * kPeriod};
        in.echo_down = {32.0 - p.x(2), 90.0, k * kPeriod};
      },
      [&](int, const Outputs&, const LinearPlant& plant) { peak = std::fmax(peak, plant.x(2)); });
  DOUBLES_EQUAL(28.5, out.depth_setpoint_m, 1e-9);
  CHECK((out.faults & bit(FaultId::setpoint_clipped)) != 0U);
  CHECK((out.faults & bit(FaultId::min_altitude)) == 0U);
  DOUBLES_EQUAL(28.5, p.x(2), 0.3);
  std::printf("\n  min altitude: peak %.3f m (seabed 32 m)", peak);
  CHECK(peak < 29.0);
}

// The same guard's preview: the seabed under the vehicle at 32 m, the beam ahead on a shelf at 24 m
// (a sounder's range r with z + r cos(30 deg + theta) = 24). The ceiling is 24 - 3.5 = 20.5 m
// before the shelf is under the vehicle (without a speed there is no extrapolation along the
// slope); with envelope.min_altitude_preview_s = 0 only the seabed under it counts: 28.5 m.
TEST(AutopilotFailsafe, TheMinAltitudeCeilingLooksAheadWithTheBeamAhead) {
  for (const double preview : {5.0, 0.0}) {
    Autopilot ap;
    AutopilotConfig c = cristi1990_config();
    c.envelope.min_altitude_preview_s = preview;
    CHECK(ap.init(c).ok());
    LinearPlant p{c.model};
    p.x(2) = 10.0;
    const Outputs out = fly(
        ap, p, c, 300 * 50,
        [&](int k, Inputs& in) {
          in.setpoint = {31.0, 0.0, 1.8, k * kPeriod};
          in.echo_down = {32.0 - p.x(2), 90.0, k * kPeriod};
          in.echo_ahead = {(24.0 - p.x(2)) / std::cos(c.health.echo_ahead_beam_angle_rad + p.x(1)), 90.0, k * kPeriod};
        },
        [&](int, const Outputs&, const LinearPlant&) {});
    DOUBLES_EQUAL(preview > 0.0 ? 20.5 : 28.5, out.depth_setpoint_m, 1e-6);
    DOUBLES_EQUAL(preview > 0.0 ? 20.5 : 28.5, p.x(2), 0.3);
  }
}

// A configured mission through the core: 10 m until settled (0.2 m for 5 s), then 15 m for 30 s,
// then SURFACE (mission_end), and at the surface (0.5 m) for 5 s: IDLE (surfaced).
TEST(AutopilotFailsafe, AConfiguredMissionFliesItsLegsThenSurfacesAndDisarms) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.mode = Mode::armed;
  c.start.fly_mission = true;
  guidance::MissionLeg l;
  l.kind = guidance::LegKind::depth;
  l.target = 10.0;
  l.end = guidance::LegEnd::until_settled;
  l.tolerance = 0.2;
  l.hold_s = 5.0;
  l.timeout_s = 300.0;
  c.mission.legs[0] = l;
  l.target = 15.0;
  l.end = guidance::LegEnd::duration;
  l.duration_s = 30.0;
  l.cruise = false;
  l.rpm = 700.0;
  c.mission.legs[1] = l;
  c.mission.count = 2;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  int leg2_at = -1, surface_at = -1, idle_at = -1;
  (void)fly(
      ap, p, c, 600 * 50, [](int, Inputs&) {},
      [&](int k, const Outputs& o, const LinearPlant&) {
        if (k == 0) {
          CHECK(o.mode == Mode::depth && o.cause == TransitionCause::boot_complete);
          LONGS_EQUAL(1, o.mission_leg);
          DOUBLES_EQUAL(500.0, o.thruster_cmd_rpm, 0.0);
        }
        if (o.mission_leg == 2 && leg2_at < 0) {
          leg2_at = k;
          CHECK(o.mode == Mode::depth && o.previous_mode == Mode::depth);  // a new leg, not a new mode
        }
        if (leg2_at >= 0 && o.mission_leg == 2) DOUBLES_EQUAL(700.0, o.thruster_cmd_rpm, 0.0);
        if (o.mode == Mode::surface && surface_at < 0) {
          surface_at = k;
          CHECK(o.cause == TransitionCause::mission_end);
          LONGS_EQUAL(0, o.mission_leg);
        }
        if (o.mode == Mode::idle && idle_at < 0) {
          idle_at = k;
          CHECK(o.previous_mode == Mode::surface && o.cause == TransitionCause::surfaced);
          DOUBLES_EQUAL(0.0, o.thruster_cmd_rpm, 0.0);
        }
      });
  std::printf("\n  mission: leg 2 at cycle %d, SURFACE at %d, IDLE at %d", leg2_at, surface_at, idle_at);
  CHECK(leg2_at > 0);
  LONGS_EQUAL(leg2_at + 30 * 50, surface_at);  // the 30 s leg, to the cycle
  CHECK(idle_at > surface_at + 5 * 50);
}

TEST(AutopilotFailsafe, BootWaitsForTheFirstValidDepth) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  Inputs in = sense(p, c, 0.0, 0);
  in.pressure.stamp_s = -1.0;  // nothing heard yet
  Outputs out = ap.step(in);
  CHECK(out.mode == Mode::boot);
  DOUBLES_EQUAL(0.0, out.plane_cmd_rad, 0.0);
  DOUBLES_EQUAL(0.0, out.thruster_cmd_rpm, 0.0);
  out = ap.step(sense(p, c, kPeriod, 1, true, &out));
  CHECK(out.previous_mode == Mode::boot && out.mode == Mode::depth);
  CHECK(out.cause == TransitionCause::boot_complete);
}
