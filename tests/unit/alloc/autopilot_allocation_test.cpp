// Proof that Autopilot::step() allocates nothing on the mode, mission, health and failsafe paths:
// 10^5 cycles against Cristi1990's linear plant that go BOOT -> IDLE -> ARMED -> a configured
// mission (depth, pitch and until-settled legs) -> DEGRADED on a lost gyro (the depth-only
// observer twin) -> ABORT on a lost depth sensor -> disarmed at the surface -> armed again, over
// and over, with the health monitor, the failsafe policy and the self-tuning law's on-line
// re-design running throughout; then every law of the law table through the same paths.
#include <cstdint>

#include "autopilot/law_table.hpp"
#include "../autopilot/autopilot_bench.hpp"
#include "allocation_counter.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using autopilot::Mode;
using autopilot::ModeRequest;
namespace counter = divepilot::test::allocation_counter;

TEST_GROUP(AutopilotAllocation){};

namespace {

template <class Plant>
void fly(autopilot::Autopilot& ap, const autopilot::AutopilotConfig& c, Plant& p, int episodes);

void fly_every_mode(autopilot::Law law, int episodes) {
  autopilot::AutopilotConfig c = test::cristi1990_config();
  c.law = law;
  // Gains for the PID cascade on this linear vehicle (feet): a slow but stable loop.
  c.params<control::PidCascadeLaw>().depth = {0.02, 0.0006, 0.0};
  c.params<control::PidCascadeLaw>().pitch = {1.7, 0.05, 0.0};
  // Yang2016's law with the two additions the REMUS configurations turn on.
  c.params<control::SosmRhnnLaw>().plane_filter_s = 0.1;
  c.params<control::SosmRhnnLaw>().max_pitch_rate_rad_s = 0.12;
  c.measured = control::MeasuredChannels{true, true, true, {1.0, 1.0, 1.0}};  // q, theta, z: a twin is designed
  c.start.mode = Mode::idle;
  guidance::MissionLeg dive;
  dive.target = 20.0;
  dive.duration_s = 120.0;
  guidance::MissionLeg pitch;
  pitch.kind = guidance::LegKind::pitch;
  pitch.target = 0.05;
  pitch.duration_s = 20.0;
  guidance::MissionLeg settle;
  settle.target = 10.0;
  settle.end = guidance::LegEnd::until_settled;
  settle.timeout_s = 100.0;
  c.mission.legs[0] = dive;
  c.mission.legs[1] = pitch;
  c.mission.legs[2] = settle;
  c.mission.count = 3;
  // The laws of the redefined output fly REMUS 100's 4-state model (the one they design on) with
  // its reduced pitch model as the 3-state one; the others Cristi1990's.
  const bool four_state = autopilot::law_entry(law).needs_heave_pitch_state;
  if (four_state) {
    c.model = model::DivePlaneModel{0.36975, 0.70353, -1.75094, 1.54};
    c.heave_pitch_model = test::remus100_jacobian_154();
    c.guidance.enabled = true;  // they need the reference's derivatives
    c.guidance.lambda_rad_s = 1.0;
    c.guidance.max_depth_rate_m_s = 0.5;
    c.params<control::InverseServoLaw>().plane_filter_s = 0.1;  // as the REMUS configuration flies them
    c.params<control::IntegralSmcLaw>().plane_filter_s = 0.1;
    c.params<control::InverseServoLaw>().depth.servo_omega_rad_s = 0.657;  // the servocompensator too
  }
  autopilot::Autopilot ap;
  const core::DesignStatus st = ap.init(c);
  CHECK_TEXT(st.ok(), st.message);
  if (four_state) {
    test::HeavePitchPlant p{c.heave_pitch_model};
    fly(ap, c, p, episodes);
  } else {
    test::LinearPlant p{c.model};
    fly(ap, c, p, episodes);
  }
}

template <class Plant>
void fly(autopilot::Autopilot& ap, const autopilot::AutopilotConfig& c, Plant& p, int episodes) {

  // One episode of 12 000 cycles (240 s): arm at 1, start the mission at 5 (dive 120 s, pitch
  // 20 s, then settle at 10 m), gyro silent 2000-2100 (DEGRADED), depth silent 8500-8600 (ABORT),
  // disarm requested once the rise reaches 0.4 m. The linear plant has no surface, so once
  // disarmed it is held there, level, as a floating vehicle would be.
  constexpr int kEpisode = 12000;
  const int kCycles = episodes * kEpisode;
  autopilot::Outputs out{};
  double request_stamp = -1.0;
  ModeRequest request = ModeRequest::none;
  int aborts = 0, degraded_cycles = 0, idles = 0, legs_seen = 0;
  counter::start();
  for (int k = 0; k < kCycles; ++k) {
    const int e = k % kEpisode;
    const double t = k * test::kPeriod;
    const bool gyro = !(e >= 2000 && e < 2100);
    autopilot::Inputs in = test::sense(p, c, t, static_cast<std::uint32_t>(k), gyro, k > 0 ? &out : nullptr);
    if (e >= 8500 && e < 8600) in.pressure.stamp_s = (k - e + 8499) * test::kPeriod;  // the last frame of 8499
    const ModeRequest wanted = e == 1 ? ModeRequest::arm : e == 5 ? ModeRequest::start_mission
                               : out.mode == Mode::abort && p.x(2) < 0.4 ? ModeRequest::disarm
                                                                      : ModeRequest::none;
    if (wanted != ModeRequest::none) {
      request = wanted;
      request_stamp = t;
    }
    in.mode_request = {request, 0.0, request_stamp};
    out = ap.step(in);
    p.step(out.plane_cmd_rad, test::kPeriod);
    if (out.mode == Mode::idle) test::set_state(p, model::StateVector{0.0, 0.0, p.x(2)});
    if (out.mode == Mode::abort && out.previous_mode != Mode::abort) ++aborts;
    if (out.mode == Mode::idle && out.previous_mode != Mode::idle) ++idles;
    if (out.degraded) ++degraded_cycles;
    if (out.mission_leg > legs_seen) legs_seen = out.mission_leg;
  }
  const long allocations = counter::stop();
  LONGS_EQUAL(0, allocations);
  // The paths really ran, every episode.
  LONGS_EQUAL(kCycles / kEpisode, aborts);
  CHECK(idles >= kCycles / kEpisode);
  CHECK(degraded_cycles >= (kCycles / kEpisode) * 100);
  LONGS_EQUAL(3, legs_seen);
}

}  // namespace

TEST(AutopilotAllocation, EveryModeAndFailsafeAllocatesNothing) {
  fly_every_mode(autopilot::law_id<control::SelfTuningSmcLaw>, 10);
}

// Every law of the table, through the same paths (fewer episodes: the law is what differs).
TEST(AutopilotAllocation, EveryLawOfTheTableAllocatesNothing) {
  for (const autopilot::LawEntry& e : autopilot::kLaws) fly_every_mode(e.id, 2);
}
