#include <algorithm>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/observer_gain.hpp"
#include "core/pole_placement.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

namespace {
template <int N>
std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix<double, N, N>& m) {
  // Dynamic size: one EigenSolver instantiation for every N (fixed sizes triple the build time).
  const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(m)};
  std::vector<std::complex<double>> v;
  for (int i = 0; i < N; ++i) v.push_back(es.eigenvalues()(i));
  std::sort(v.begin(), v.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return v;
}
template <int N>
void check_poles(const Eigen::Matrix<double, N, N>& m, std::vector<std::complex<double>> want,
                 double tol) {
  std::sort(want.begin(), want.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  const auto got = sorted_eigenvalues<N>(m);
  for (int i = 0; i < N; ++i) {
    DOUBLES_EQUAL(want[static_cast<std::size_t>(i)].real(), got[static_cast<std::size_t>(i)].real(), tol);
    DOUBLES_EQUAL(want[static_cast<std::size_t>(i)].imag(), got[static_cast<std::size_t>(i)].imag(), tol);
  }
}
Eigen::Matrix3d dive_a() {
  Eigen::Matrix3d a;
  a << -0.7, -0.03, 0.0, 1.0, 0.0, 0.0, 0.0, -6.0, 0.0;
  return a;
}
}  // namespace

TEST_GROUP(PolePlacement){};

TEST(PolePlacement, CharacteristicPolynomialOfCristi1990Poles) {
  // s (s + 0.25)(s + 0.27) = s^3 + 0.52 s^2 + 0.0675 s
  Eigen::Vector3d c;
  CHECK(characteristic_polynomial<3>({0.0, -0.25, -0.27}, c).ok());
  DOUBLES_EQUAL(0.0, c(0), 1e-15);
  DOUBLES_EQUAL(0.0675, c(1), 1e-15);
  DOUBLES_EQUAL(0.52, c(2), 1e-15);
}

TEST(PolePlacement, ThreeStateDivePlanePlacesRequestedPoles) {
  const Eigen::Vector3d b(-0.035, 0.0, 0.0);
  Eigen::RowVector3d k;
  CHECK(place_poles<3>(dive_a(), b, {0.0, -0.25, -0.27}, k).ok());
  check_poles<3>(dive_a() - b * k, {0.0, -0.25, -0.27}, 1e-9);
  // Closed form for this companion structure: a1 + b k1 = 0.52, a2 + b k2 = 0.0675, k3 = 0.
  DOUBLES_EQUAL((0.52 - 0.7) / -0.035, k(0), 1e-12);
  DOUBLES_EQUAL((0.0675 - 0.03) / -0.035, k(1), 1e-12);
  DOUBLES_EQUAL(0.0, k(2), 1e-12);
}

TEST(PolePlacement, ComplexPairIsPlaced) {
  const Eigen::Vector3d b(-0.035, 0.0, 0.0);
  Eigen::RowVector3d k;
  const std::complex<double> p(-0.3, 0.2);
  CHECK(place_poles<3>(dive_a(), b, {-0.5, p, std::conj(p)}, k).ok());
  check_poles<3>(dive_a() - b * k, {-0.5, p, std::conj(p)}, 1e-9);
}

TEST(PolePlacement, FourStateModelWithDepthIntegral) {
  // Dive-plane model augmented with the integral of depth error (x4' = z).
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.topLeftCorner<3, 3>() = dive_a();
  a(3, 2) = 1.0;
  const Eigen::Vector4d b(-0.035, 0.0, 0.0, 0.0);
  Eigen::RowVector4d k;
  CHECK(place_poles<4>(a, b, {-0.2, -0.25, -0.3, -0.35}, k).ok());
  check_poles<4>(a - b * k, {-0.2, -0.25, -0.3, -0.35}, 1e-9);
}

TEST(PolePlacement, UncontrollablePairIsRejected) {
  const Eigen::Vector3d b(0.0, 0.0, 1.0);  // a plane that only pushes depth cannot move pitch
  Eigen::RowVector3d k = Eigen::RowVector3d::Constant(42.0);
  const auto st = place_poles<3>(dive_a(), b, {-1.0, -2.0, -3.0}, k);
  CHECK(st.code == DesignError::not_controllable);
  DOUBLES_EQUAL(42.0, k(0), 0.0);  // output untouched on failure
}

TEST(PolePlacement, UnpairedComplexPoleIsRejected) {
  const Eigen::Vector3d b(-0.035, 0.0, 0.0);
  Eigen::RowVector3d k;
  const auto st = place_poles<3>(dive_a(), b, {-1.0, {-2.0, 1.0}, -3.0}, k);
  CHECK(st.code == DesignError::unpaired_complex_pole);
}

TEST(PolePlacement, ObserverGainByDualityFromDepthOnly) {
  const Eigen::RowVector3d c(0.0, 0.0, 1.0);
  Eigen::Vector3d l;
  CHECK(observer_gain<3>(dive_a(), c, {-4.5, -4.75, -4.95}, l).ok());
  check_poles<3>(dive_a() - l * c, {-4.5, -4.75, -4.95}, 1e-9);
}

TEST(PolePlacement, ObserverFromPitchRateOnlyIsNotObservable) {
  // Depth never appears in q' or theta': from q alone z cannot be reconstructed.
  const Eigen::RowVector3d c(1.0, 0.0, 0.0);
  Eigen::Vector3d l;
  CHECK(observer_gain<3>(dive_a(), c, {-4.5, -4.75, -4.95}, l).code == DesignError::not_observable);
}

TEST(PolePlacement, RepeatedPolesArePlacedBySingleOutputAckermann) {
  const Eigen::RowVector3d c(0.0, 0.0, 1.0);
  Eigen::Vector3d l;
  CHECK(observer_gain<3>(dive_a(), c, {-5.0, -5.0, -5.0}, l).ok());
  // A triple pole is defective: eigenvalues are only accurate to ~eps^(1/3); check the polynomial.
  const Eigen::Matrix3d m = dive_a() - l * c;
  const Eigen::Matrix3d shifted = m + 5.0 * Eigen::Matrix3d::Identity();
  CHECK((shifted * shifted * shifted).norm() < 1e-9);
}
