// Proof that the per-cycle code allocates nothing: 1e5 steps of each law, the observer, RLS,
// the self-tuning SMC with its on-line re-design, the actuator models and the default pipeline,
// with every malloc counted (allocation_counter) and Eigen's run-time malloc check armed.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "remus100_jacobian.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/nmp/inverse_servo.hpp"
#include "control/observer/full_order_observer.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "control/speed/speed_loop.hpp"
#include "core/low_pass.hpp"
#include "core/rate_limiter.hpp"
#include "core/rls.hpp"
#include "model/arx_model.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;
namespace counter = divepilot::test::allocation_counter;

namespace {
constexpr int kSteps = 100000;
const model::DivePlaneModel kNominal{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;

// Exact discrete plant (ZOH), so the plant itself costs nothing and allocates nothing.
struct Plant {
  model::StateMatrix ad;
  model::StateVector bd;
  model::StateVector x = model::StateVector::Zero();
  void step(double delta) { x = ad * x + bd * delta; }
};
Plant make_plant() {
  ObserverDesign od;
  CHECK(design_observer(kNominal, MeasuredChannels{}, {-4.5, -4.75, -4.95}, kPeriod, od).ok());
  return {od.ad, od.bd};
}
double prbs(std::uint32_t& state, int k) {
  if (k % 250 == 0) state = state * 1664525u + 1013904223u;
  return (state >> 31) ? 0.1 : -0.1;
}

void arm() {
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(false);
#endif
  counter::start();
}
long disarm() {
  const long n = counter::stop();
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(true);
#endif
  return n;
}
const model::StateVector kRef(0.0, 0.0, 100.0);
}  // namespace

TEST_GROUP(AllocationFree){};

TEST(AllocationFree, CounterSeesAHeapAllocation) {
  // The counter must be able to fail: one deliberate allocation is seen.
  counter::start();
  void* volatile p = std::malloc(64);
  const long n = counter::stop();
  std::free(p);
  CHECK(n >= 1);
  std::printf("\n  counting mechanism: %s", counter::mechanism());
}

TEST(AllocationFree, SlidingModeController) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeController smc(d, {4.0, 0.4, 0.4});
  Plant p = make_plant();
  arm();
  for (int k = 0; k < kSteps; ++k) p.step(smc.step(p.x - kRef));
  LONGS_EQUAL(0, disarm());
}

TEST(AllocationFree, ObserverBasedSmc) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.65, -0.69}, d).ok());
  SlidingModeController smc(d, {5.0, 0.2, 0.4});
  ObserverDesign od;
  CHECK(design_observer(kNominal, MeasuredChannels{}, {-6.57, -6.85, -7.13}, kPeriod, od).ok());
  LuenbergerObserver obs(od);
  Plant p = make_plant();
  double delta = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    delta = smc.step(obs.update(model::StateVector(0.0, 0.0, p.x(2)), delta) - kRef);
    p.step(delta);
  }
  LONGS_EQUAL(0, disarm());
}

// With the reference feedforward: the law input's path, a moving reference every cycle.
TEST(AllocationFree, SlidingModeControllerTrackingTheReference) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeGains g{4.0, 0.4, 0.4};
  g.reference_feedforward = 1.0;
  SlidingModeController smc(d, g);
  Plant p = make_plant();
  LawInput in;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kPeriod;
    in.reference = {20.0 * std::sin(0.05 * t), std::cos(0.05 * t), -0.05 * std::sin(0.05 * t), -0.0025 * std::cos(0.05 * t)};
    in.error = p.x - model::StateVector(0.0, 0.0, in.reference.z_m);
    p.step(smc.step(in));
  }
  LONGS_EQUAL(0, disarm());
  CHECK(p.x.allFinite());
}

// With the depth error's integral and the plane filter, through resets and PITCH-style spells
// (where the integral is set afresh): the integral-augmented design is init-only.
TEST(AllocationFree, SlidingModeControllerWithIntegralAndPlaneFilter) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode_integral(kNominal, {0.0, -0.25, -0.27}, -0.1, d).ok());
  SlidingModeGains g{4.0, 0.4, 0.4};
  g.reference_feedforward = 1.0;
  g.plane_filter_s = 0.2;
  SlidingModeController smc(d, g);
  Plant p = make_plant();
  LawInput in;
  in.dt_s = kPeriod;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kPeriod;
    in.depth_style = (k / 5000) % 4 != 3;
    if (k % 20000 == 0) smc.reset(in, in.previous_plane_rad);
    in.reference = {20.0 * std::sin(0.05 * t), std::cos(0.05 * t), -0.05 * std::sin(0.05 * t), -0.0025 * std::cos(0.05 * t)};
    in.error = p.x - model::StateVector(0.0, 0.0, in.depth_style ? in.reference.z_m : p.x(2));
    in.previous_plane_rad = smc.step(in);
    p.step(in.previous_plane_rad);
  }
  LONGS_EQUAL(0, disarm());
  CHECK(p.x.allFinite());
}

// The speed loop through resets, both rpm limits and a lost speed (NaN).
TEST(AllocationFree, SpeedLoop) {
  SpeedLoop loop;
  CHECK(loop.init({2448.0, 379.0, 0.5, 0.0010309, 0.0, 2000.0}));
  double u = 1.0, sum = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    if (k % 10000 == 0) loop.reset(1.5, u, 1455.0);
    const double target = (k / 3000) % 2 == 0 ? 2.0 : 1.0;
    const double rpm = loop.step(target, (k % 997) == 0 ? NAN : u, kPeriod);
    u += kPeriod * (0.0010309 * rpm - u) / 6.46;
    sum += rpm;
  }
  LONGS_EQUAL(0, disarm());
  CHECK(std::isfinite(sum));
}

// The Kalman gain on the twin (designed at init: the Riccati solver allocates there, not here).
TEST(AllocationFree, FullOrderObserverWithTheKalmanTwin) {
  model::HeavePitchModel m;  // as below
  m.a << -1.0, 0.5, 0.0, 0.0, 0.3, -0.7, -0.03, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -1.5, 0.0;
  m.b << 0.1, -0.035, 0.0, 0.0;
  FullOrderChannels ch;
  ch.pitch = true;
  DepthOnlyKalman k;
  k.enabled = true;
  FullOrderObserver obs;
  CHECK(obs.init(m, ch, {-1.0, -1.2, -1.4, -1.6}, -0.3, kPeriod, 50, k).ok());
  double sum = 0.0;
  arm();
  for (int i = 0; i < kSteps; ++i) sum += obs.update(0.0, 0.01, 10.0, 0.01, (i / 100) % 2 == 0)(3);
  LONGS_EQUAL(0, disarm());
  CHECK(std::isfinite(sum));
}

// The 4-state observer with its depth-only twin, switching between them (gyro lost and back).
TEST(AllocationFree, FullOrderObserverAndItsTwin) {
  model::HeavePitchModel m;  // a stable 4-state model: heave and pitch damped, z' = w - U theta
  m.a << -1.0, 0.5, 0.0, 0.0, 0.3, -0.7, -0.03, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -1.5, 0.0;
  m.b << 0.1, -0.035, 0.0, 0.0;
  FullOrderChannels ch;
  ch.pitch = true;
  FullOrderObserver obs;
  CHECK(obs.init(m, ch, {-1.0, -1.2, -1.4, -1.6}, -0.3, kPeriod, 50).ok());
  double sum = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) sum += obs.update(0.0, 0.01, 10.0, 0.01, (k / 100) % 2 == 0)(3);
  LONGS_EQUAL(0, disarm());
  CHECK(std::isfinite(sum));
}

// Chockalingam's inverse law with its servocompensator (designed at init, stepped here).
TEST(AllocationFree, InverseServo) {
  const model::HeavePitchModel m = test::remus100_jacobian_154();
  InverseServoParams p;
  p.servo_omega_rad_s = 0.657;
  InverseServo law;
  CHECK(law.init(m, p, kPeriod).ok());
  model::HeavePitchVector x(0.01, 0.0, -0.02, 10.0);
  double sum = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) sum += law.step(x, 10.5, 0.1, 0.0, 0.0);
  LONGS_EQUAL(0, disarm());
  CHECK(std::isfinite(sum));
}

TEST(AllocationFree, AdaptiveSmc) {
  AdaptiveSmcDesign d;
  CHECK(design_adaptive_smc(kNominal, {-0.5, -0.25, -0.27}, d).ok());
  AdaptiveSmcGains g;
  g.k_lower = d.k_nominal.array() - 10.0;
  g.k_upper = d.k_nominal.array() + 10.0;
  AdaptiveSlidingModeController asmc(d, g, kPeriod);
  Plant p = make_plant();
  arm();
  for (int k = 0; k < kSteps; ++k) p.step(asmc.step(p.x - kRef));
  LONGS_EQUAL(0, disarm());
}

TEST(AllocationFree, RlsLeastSquaresAndInstrumentalVariables) {
  core::RlsConfig<4> cfg;
  core::Rls<4> rls(cfg);
  std::uint32_t s = 1;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    const core::Rls<4>::Vec phi(prbs(s, k), prbs(s, k + 3), 0.5, -0.2);
    if (k % 2 == 0) {
      rls.update(phi, 0.3);
    } else {
      rls.update_instrumental(phi, phi, 0.3);
    }
  }
  LONGS_EQUAL(0, disarm());
}

TEST(AllocationFree, SelfTuningSmcWithOnlineRedesign) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningConfig c;
  c.rls.initial_covariance = 1e8;
  c.rls.trace_ceiling = 1e9;
  c.rls.forgetting = 0.999;
  c.rls.excitation_forgetting = 0.99;
  c.rls.excitation_threshold = 1e-9;
  c.rls.lower = core::Rls<4>::Vec(0.0, -1.0, -1.0, -1.0);
  c.rls.upper = core::Rls<4>::Vec(2.0, 0.0, 1.0, 1.0);
  CHECK(model::continuous_to_arx(kNominal, kPeriod * c.decimation, c.initial).ok());
  c.min_samples = 40;
  c.residual_ms_max = 1e-6;
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, c);
  Plant p = make_plant();
  std::uint32_t s = 7;
  double delta = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    // Control output replaced by a PRBS so the estimate is excited and trusted: the re-design
    // path (conversion, pole placement, null vector) runs inside the counted window.
    (void)st.step(p.x - kRef, p.x(0), delta);
    delta = prbs(s, k);
    p.step(delta);
  }
  const long n = disarm();
  std::printf("\n  self-tuning re-designs inside the counted window: %d", st.redesigns());
  CHECK(st.redesigns() > 100);
  LONGS_EQUAL(0, n);
}

TEST(AllocationFree, ActuatorModelsAndFilters) {
  SternPlaneServo servo({0.4, 0.35, 0.1, 1.0, 0.001}, kPeriod);
  ThrusterShaft shaft({0.5, 1.0, 0.0, 1500.0}, kPeriod);
  core::LowPass lp(0.3, kPeriod);
  core::RateLimiter rl(0.5, kPeriod);
  std::uint32_t s = 3;
  double sink = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    const double u = prbs(s, k);
    sink += servo.step(u) + shaft.step(1000.0 * u) + lp.step(u) + rl.step(u);
  }
  LONGS_EQUAL(0, disarm());
  CHECK(sink == sink);
}

TEST(AllocationFree, DefaultPipelineObserverRlsSmcActuator) {
  // The default cycle: observer (depth + pitch channels) -> self-tuning SMC (RLS every cycle,
  // SMC) -> stern-plane servo model whose predicted angle feeds observer and RLS next cycle.
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningConfig c;
  CHECK(model::continuous_to_arx(kNominal, kPeriod * c.decimation, c.initial).ok());
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, c);
  MeasuredChannels ch;
  ch.pitch = true;
  ObserverDesign od;
  CHECK(design_observer(kNominal, ch, {-4.5, -4.75, -4.95}, kPeriod, od).ok());
  LuenbergerObserver obs(od);
  SternPlaneServo servo({0.4, 0.35, 0.1, 1.0, 0.0}, kPeriod);
  Plant p = make_plant();
  double applied = 0.0;
  arm();
  for (int k = 0; k < kSteps; ++k) {
    const model::StateVector& xh = obs.update(p.x, applied);
    const double cmd = st.step(xh - kRef, p.x(0), applied);
    applied = servo.step(cmd);
    p.step(applied);
  }
  LONGS_EQUAL(0, disarm());
}
