// The Riccati solvers (core/riccati.hpp) against closed-form solutions of 1- and 2-state problems,
// and by their residuals and closed-loop stability on REMUS 100's 4-state heave-pitch model with
// the integral and servocompensator states Chockalingam's LQR design adds (7 states).
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "core/riccati.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

namespace {

template <int N, int M>
double care_residual(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                     const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                     const Eigen::Matrix<double, N, N>& p) {
  return (a.transpose() * p + p * a - p * b * r.inverse() * b.transpose() * p + q).norm();
}

template <int N, int M>
double dare_residual(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                     const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                     const Eigen::Matrix<double, N, N>& p) {
  const Eigen::Matrix<double, M, M> s = r + b.transpose() * p * b;
  return (a.transpose() * p * a - a.transpose() * p * b * s.inverse() * b.transpose() * p * a + q - p).norm();
}

using M1 = Eigen::Matrix<double, 1, 1>;

}  // namespace

TEST_GROUP(Riccati){};

// 1 state: 2 a p − (b² / r) p² + q = 0, whose positive root is p = r (a + sqrt(a² + b² q / r)) / b².
TEST(Riccati, ContinuousScalarIsTheClosedForm) {
  for (const double a : {-0.5, 0.0, 1.0, 3.0}) {
    const double b = 2.0, q = 3.0, r = 0.5;
    M1 p, k;
    Eigen::Matrix<double, 1, 1> kk;
    CHECK((solve_care<1, 1>(M1{a}, M1{b}, M1{q}, M1{r}, p, kk).ok()));
    const double expected = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    DOUBLES_EQUAL(expected, p(0), 1e-10 * expected);
    DOUBLES_EQUAL(b * expected / r, kk(0), 1e-9);
    CHECK(a - b * kk(0) < 0.0);  // stabilising
  }
}

// The double integrator with Q = I, R = 1: P = [[√3, 1], [1, √3]], K = [1, √3].
TEST(Riccati, ContinuousDoubleIntegratorIsTheClosedForm) {
  Eigen::Matrix2d a;
  a << 0.0, 1.0, 0.0, 0.0;
  const Eigen::Vector2d b(0.0, 1.0);
  Eigen::Matrix2d p;
  Eigen::Matrix<double, 1, 2> k;
  CHECK((solve_care<2, 1>(a, b, Eigen::Matrix2d::Identity(), M1{1.0}, p, k).ok()));
  const double s3 = std::sqrt(3.0);
  DOUBLES_EQUAL(s3, p(0, 0), 1e-10);
  DOUBLES_EQUAL(1.0, p(0, 1), 1e-10);
  DOUBLES_EQUAL(1.0, p(1, 0), 1e-10);
  DOUBLES_EQUAL(s3, p(1, 1), 1e-10);
  DOUBLES_EQUAL(1.0, k(0), 1e-10);
  DOUBLES_EQUAL(s3, k(1), 1e-10);
}

// 1 state: p = a² p − a² b² p² / (r + b² p) + q, i.e. b² p² + (r − a² r − q b²) p − q r = 0.
TEST(Riccati, DiscreteScalarIsTheClosedForm) {
  for (const double a : {0.5, 1.0, 1.2, -2.0}) {
    const double b = 0.7, q = 2.0, r = 0.3;
    M1 p;
    M1 k;
    CHECK((solve_dare<1, 1>(M1{a}, M1{b}, M1{q}, M1{r}, p, k).ok()));
    const double lin = r - a * a * r - q * b * b;
    const double expected = (-lin + std::sqrt(lin * lin + 4.0 * b * b * q * r)) / (2.0 * b * b);
    DOUBLES_EQUAL(expected, p(0), 1e-10 * expected);
    DOUBLES_EQUAL(a * b * expected / (r + b * b * expected), k(0), 1e-10);
    CHECK(std::fabs(a - b * k(0)) < 1.0);  // stabilising
  }
}

// The double integrator sampled at T with the weights Q T, R T: the discrete problem has no short
// closed form, so it is checked by its residual and by its limit, the continuous solution
// [[√3, 1], [1, √3]], which it approaches to O(T) (measured at T = 1 ms: P11 = 1.73255).
TEST(Riccati, DiscreteDoubleIntegratorApproachesTheContinuousSolution) {
  const double t = 1e-3;
  Eigen::Matrix2d a;
  a << 1.0, t, 0.0, 1.0;
  const Eigen::Vector2d b(0.5 * t * t, t);
  Eigen::Matrix2d p;
  Eigen::Matrix<double, 1, 2> k;
  const Eigen::Matrix2d q = Eigen::Matrix2d::Identity() * t;
  const M1 r{t};
  CHECK((solve_dare<2, 1>(a, b, q, r, p, k).ok()));
  CHECK((dare_residual<2, 1>(a, b, q, r, p) < 1e-12 * p.norm()));
  const double s3 = std::sqrt(3.0);
  DOUBLES_EQUAL(s3, p(0, 0), 5e-3);
  DOUBLES_EQUAL(1.0, p(0, 1), 5e-3);
  DOUBLES_EQUAL(s3, p(1, 1), 5e-3);
}

// REMUS 100 at 1.54 m/s (divepilot-design's Jacobian, [w, q, θ, z]: open-loop unstable, a pitch
// pair at 0.39 ± 0.39j), with an integral of the depth error and a servocompensator pair at
// ω0 = 0.657 rad/s on it: 7 states. The residual ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖ is at rounding level
// against ‖P‖, and A − BK is Hurwitz; the same of the 50 Hz discretisation and the DARE.
TEST(Riccati, RemusWithIntegralAndServocompensatorResidualsAndStability) {
  Eigen::Matrix<double, 7, 7> a = Eigen::Matrix<double, 7, 7>::Zero();
  a.topLeftCorner<4, 4>() << -1.13918, 0.60431, 0.01324, 0.0,  //
      4.76480, -0.50376, -0.70556, 0.0,                         //
      0.0, 1.0, 0.0, 0.0,                                       //
      0.99853, 0.0, -1.54227, 0.0;
  a(4, 3) = 1.0;  // ∫ z
  a(5, 6) = 1.0;  // servocompensator: xc1' = xc2, xc2' = −ω0² xc1 + z
  a(6, 5) = -0.657 * 0.657;
  a(6, 3) = 1.0;
  Eigen::Matrix<double, 7, 1> b = Eigen::Matrix<double, 7, 1>::Zero();
  b.head<4>() << -0.29730, -1.68206, 0.0, 0.0;
  Eigen::Matrix<double, 7, 7> q = Eigen::Matrix<double, 7, 7>::Identity() * 0.1;
  q(3, 3) = 1.0;
  const M1 r{10.0};
  Eigen::Matrix<double, 7, 7> p;
  Eigen::Matrix<double, 1, 7> k;
  const DesignStatus st = solve_care<7, 1>(a, b, q, r, p, k);
  CHECK_TEXT(st.ok(), st.message);
  CHECK((care_residual<7, 1>(a, b, q, r, p) < 1e-9 * p.norm()));
  const Eigen::EigenSolver<Eigen::MatrixXd> cl(Eigen::MatrixXd(a - b * k));
  for (int i = 0; i < 7; ++i) CHECK(cl.eigenvalues()(i).real() < 0.0);

  // The same sampled at 50 Hz (forward Euler is enough for a residual and a stability check).
  const double t = 0.02;
  const Eigen::Matrix<double, 7, 7> ad = Eigen::Matrix<double, 7, 7>::Identity() + a * t;
  const Eigen::Matrix<double, 7, 1> bd = b * t;
  Eigen::Matrix<double, 7, 7> pd;
  Eigen::Matrix<double, 1, 7> kd;
  CHECK((solve_dare<7, 1>(ad, bd, q * t, M1{r(0) * t}, pd, kd).ok()));
  CHECK((dare_residual<7, 1>(ad, bd, q * t, M1{r(0) * t}, pd) < 1e-9 * pd.norm()));
  const Eigen::EigenSolver<Eigen::MatrixXd> cld(Eigen::MatrixXd(ad - bd * kd));
  for (int i = 0; i < 7; ++i) CHECK(std::abs(cld.eigenvalues()(i)) < 1.0);
}

// No stabilising solution: an unstable mode B cannot reach, a non-finite input, a singular R.
TEST(Riccati, FailuresAreReported) {
  Eigen::Matrix2d a;
  a << 1.0, 0.0, 0.0, -1.0;
  const Eigen::Vector2d b(0.0, 1.0);  // the unstable first state is not reachable
  Eigen::Matrix2d p;
  Eigen::Matrix<double, 1, 2> k;
  CHECK_FALSE((solve_care<2, 1>(a, b, Eigen::Matrix2d::Identity(), M1{1.0}, p, k).ok()));
  CHECK_FALSE((solve_dare<2, 1>(a * 1.5, b, Eigen::Matrix2d::Identity(), M1{1.0}, p, k).ok()));
  CHECK((solve_care<2, 1>(a, b, Eigen::Matrix2d::Identity() * NAN, M1{1.0}, p, k).code == DesignError::not_finite));
  CHECK((solve_dare<2, 1>(a, b, Eigen::Matrix2d::Identity(), M1{0.0}, p, k).code == DesignError::bad_argument));
}
