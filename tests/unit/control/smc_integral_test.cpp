// smc.integral_pole_per_s and smc.plane_filter_s (control/smc/): Cristi1990's surface designed on
// the model augmented with zeta' = z, on the paper's linear model (a1 = 0.7, a2 = 0.03,
// b = -0.035, U0 = 6 ft/s, poles (0, -0.25, -0.27), kn = 4, phi = 0.4), and the plane's low-pass.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "closed_loop.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "control/smc/sliding_mode_design.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {

const model::DivePlaneModel kModel{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;
constexpr double kIntegralPole = -0.1;

using Matrix4 = Eigen::Matrix<double, 4, 4>;
using Vector4 = Eigen::Matrix<double, 4, 1>;

SlidingModeDesign integral_design() {
  SlidingModeDesign d;
  CHECK(design_sliding_mode_integral(kModel, {0.0, -0.25, -0.27}, kIntegralPole, d).ok());
  return d;
}

Matrix4 augmented_a() {
  Matrix4 a = Matrix4::Zero();
  a.topLeftCorner<3, 3>() = kModel.a_matrix();
  a(3, model::kDepth) = 1.0;
  return a;
}

Vector4 augmented_b() {
  Vector4 b = Vector4::Zero();
  b.head<3>() = kModel.b_vector();
  return b;
}

// Sorted real parts, the imaginary parts checked to vanish.
std::array<double, 4> real_eigenvalues(const Matrix4& m) {
  const Eigen::EigenSolver<Matrix4> es(m);
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i) {
    DOUBLES_EQUAL(0.0, es.eigenvalues()(i).imag(), 1e-9);
    r[static_cast<std::size_t>(i)] = es.eigenvalues()(i).real();
  }
  std::sort(r.begin(), r.end());
  return r;
}

// Flies the linear model with an unknown plane offset d (the vehicle flies delta + d) from rest at
// the commanded depth; returns z at the end of 1200 s.
double final_depth_error(SlidingModeController& smc, double offset_rad) {
  model::StateVector x = model::StateVector::Zero();
  for (int k = 0; k < 60000; ++k) {
    LawInput in;
    in.error = x;
    in.dt_s = kPeriod;
    const double delta = smc.step(in);
    for (int i = 0; i < 4; ++i) x = test::rk4(kModel, x, delta + offset_rad, kPeriod / 4.0);
  }
  return x(model::kDepth);
}

}  // namespace

TEST_GROUP(SmcIntegral){};

// The design is Cristi1990's on [q, theta, z, zeta]: eig(A - b k) = (0, -0.25, -0.27, -0.1) with
// zeta's gain 0 (its column of A is zero), and s the left null vector of that closed loop.
TEST(SmcIntegral, TheAugmentedClosedLoopHasTheFourPolesAndSIsItsLeftNullVector) {
  const SlidingModeDesign d = integral_design();
  Eigen::Matrix<double, 1, 4> k4;
  k4 << d.k, 0.0;
  const Matrix4 ac = augmented_a() - augmented_b() * k4;
  const std::array<double, 4> eig = real_eigenvalues(ac);
  DOUBLES_EQUAL(-0.27, eig[0], 1e-9);
  DOUBLES_EQUAL(-0.25, eig[1], 1e-9);
  DOUBLES_EQUAL(-0.1, eig[2], 1e-9);
  DOUBLES_EQUAL(0.0, eig[3], 1e-9);
  Vector4 s4;
  s4 << d.s, d.s_integral;
  CHECK((s4.transpose() * ac).cwiseAbs().maxCoeff() < 1e-12);
  DOUBLES_EQUAL(1.0, d.s(model::kPitchRate), 0.0);
  DOUBLES_EQUAL(-0.035, d.s_t_b, 1e-15);
  CHECK(d.s_integral != 0.0);
}

// Inside the boundary layer the law is linear: delta = -k x - dir kn (s^T x + s_i zeta) / phi, and
// sigma' = -|s^T b| kn / phi sigma, so the closed loop's poles are the three of the surface and
// -0.035 x 4 / 0.4 = -0.35.
TEST(SmcIntegral, InsideTheLayerTheClosedLoopHasTheSurfacePolesAndTheReachingPole) {
  const SlidingModeDesign d = integral_design();
  Vector4 s4;
  s4 << d.s, d.s_integral;
  Eigen::Matrix<double, 1, 4> k4;
  k4 << d.k, 0.0;
  const double direction = d.s_t_b < 0.0 ? -1.0 : 1.0;
  const Matrix4 closed = augmented_a() - augmented_b() * (k4 + direction * 4.0 / 0.4 * s4.transpose());
  const std::array<double, 4> eig = real_eigenvalues(closed);
  DOUBLES_EQUAL(-0.35, eig[0], 1e-9);
  DOUBLES_EQUAL(-0.27, eig[1], 1e-9);
  DOUBLES_EQUAL(-0.25, eig[2], 1e-9);
  DOUBLES_EQUAL(-0.1, eig[3], 1e-9);
  // And the controller computes exactly that law: its first step sets zeta so that it flies the
  // plane flown (0 here), then integrates this step's depth error.
  SlidingModeController smc(d, {4.0, 0.4, 10.0});
  const model::StateVector x(0.001, -0.002, 0.3);
  LawInput in;
  in.error = x;
  in.dt_s = kPeriod;
  in.previous_plane_rad = 0.0;
  DOUBLES_EQUAL(0.0, smc.step(in), 1e-12);
  const double zeta = smc.depth_integral() - 0.3 * kPeriod;
  const double sigma = d.s.dot(x) + d.s_integral * zeta;
  DOUBLES_EQUAL(0.0, -d.k.dot(x) - direction * 4.0 * sigma / 0.4, 1e-12);
}

// A constant unknown plane offset of 0.02 rad: the published law settles where the plane cancels
// it, b (delta + d) = 0 with q = theta = 0, so -k_z z - dir kn s_z z / phi = -d, i.e.
// z = d / (k_z + dir kn s_z / phi); with the integral every equilibrium has zeta' = z = 0.
TEST(SmcIntegral, AConstantPlaneOffsetLeavesNoDepthErrorWithTheIntegral) {
  constexpr double kOffset = 0.02;
  SlidingModeDesign published;
  CHECK(design_sliding_mode(kModel, {0.0, -0.25, -0.27}, published).ok());
  SlidingModeController plain(published, {4.0, 0.4, 10.0});
  const double direction = published.s_t_b < 0.0 ? -1.0 : 1.0;
  const double expected = kOffset / (published.k(model::kDepth) + direction * 4.0 * published.s(model::kDepth) / 0.4);
  DOUBLES_EQUAL(expected, final_depth_error(plain, kOffset), 1e-6 * std::fabs(expected));
  CHECK(std::fabs(expected) > 0.1);  // ft: a real offset to remove

  SlidingModeController with_integral(integral_design(), {4.0, 0.4, 10.0});
  DOUBLES_EQUAL(0.0, final_depth_error(with_integral, kOffset), 1e-6);
}

// A law taking over flies the plane flown (inside the layer), and again after a PITCH-style spell,
// where zeta is out of sigma.
TEST(SmcIntegral, ResetAndAReturnToDepthStyleAreBumpless) {
  SlidingModeController smc(integral_design(), {4.0, 0.4, 10.0});
  LawInput in;
  in.error = model::StateVector(0.002, 0.01, -1.5);
  in.dt_s = kPeriod;
  smc.reset(in, 0.123);
  DOUBLES_EQUAL(0.123, smc.step(in), 1e-12);
  in.depth_style = false;
  in.error(model::kDepth) = 0.0;
  const double pitch_style = smc.step(in);
  DOUBLES_EQUAL(0.0, smc.depth_integral(), 0.0);
  DOUBLES_EQUAL(smc.design().s.dot(in.error), smc.sigma(), 1e-15);
  in.depth_style = true;
  in.error(model::kDepth) = 2.0;
  in.previous_plane_rad = pitch_style;
  DOUBLES_EQUAL(pitch_style, smc.step(in), 1e-12);
}

// Anti-windup: the integral is held while the plane is at its limit (a pitch rate of 2 rad/s asks
// for k_q q = 10 rad, beyond what the switching term can offset), and runs again inside it.
TEST(SmcIntegral, TheIntegralIsHeldWhileThePlaneIsLimited) {
  SlidingModeController smc(integral_design(), {4.0, 0.4, 0.4});
  LawInput in;
  in.error = model::StateVector(2.0, 0.0, 5.0);
  in.dt_s = kPeriod;
  smc.step(in);
  CHECK(smc.limited());
  const double held = smc.depth_integral();
  for (int k = 0; k < 100; ++k) smc.step(in);
  CHECK(smc.limited());
  DOUBLES_EQUAL(held, smc.depth_integral(), 0.0);
  in.error = model::StateVector(0.0, 0.0, 0.1);
  smc.reset(in, 0.0);
  smc.step(in);
  CHECK_FALSE(smc.limited());
  const double first = smc.depth_integral();
  smc.step(in);
  CHECK_FALSE(smc.limited());
  DOUBLES_EQUAL(first + 0.1 * kPeriod, smc.depth_integral(), 1e-12);
}

TEST(SmcIntegral, BadIntegralPolesAreRefused) {
  SlidingModeDesign d;
  for (const double pole : {0.0, 0.1, std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    CHECK(design_sliding_mode_integral(kModel, {0.0, -0.25, -0.27}, pole, d).code == core::DesignError::bad_argument);
  }
  CHECK(design_sliding_mode_integral(kModel, {-0.2, -0.25, -0.27}, -0.1, d).code == core::DesignError::no_pole_at_zero);
}

// plane_filter_s: y <- y + (1 - e^(-T/tau)) (u - y) of the unfiltered law, from the plane flown at
// the reset.
TEST(SmcIntegral, ThePlaneFilterIsTheExactFirstOrderLagOfTheLaw) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kModel, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeGains filtered_gains{4.0, 0.4, 10.0};
  filtered_gains.plane_filter_s = 0.2;
  SlidingModeController filtered(d, filtered_gains);
  SlidingModeController raw(d, {4.0, 0.4, 10.0});
  LawInput in;
  in.dt_s = kPeriod;
  filtered.reset(in, 0.05);
  const double alpha = 1.0 - std::exp(-kPeriod / 0.2);
  double y = 0.05;
  for (int k = 0; k < 50; ++k) {
    in.error = model::StateVector(0.01 * std::sin(0.3 * k), 0.02, 0.5 - 0.01 * k);
    const double u = raw.step(in);
    y += alpha * (u - y);
    DOUBLES_EQUAL(y, filtered.step(in), 1e-12);
  }
}
