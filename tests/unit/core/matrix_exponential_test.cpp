#include <cmath>

#include <Eigen/Core>

#include "core/discretise.hpp"
#include "core/matrix_exponential.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

TEST_GROUP(MatrixExponential){};

TEST(MatrixExponential, NilpotentIsExactPolynomial) {
  Eigen::Matrix3d n;
  n << 0, 1, 0, 0, 0, 1, 0, 0, 0;  // e^N = I + N + N^2/2
  Eigen::Matrix3d e;
  CHECK(matrix_exponential<3>(n * 2.0, e).ok());
  Eigen::Matrix3d want;
  want << 1, 2, 2, 0, 1, 2, 0, 0, 1;
  CHECK((e - want).norm() < 1e-13);
}

TEST(MatrixExponential, RotationGeneratorGivesCosSin) {
  const double w = 3.7;  // large enough to need several squarings
  Eigen::Matrix2d m;
  m << 0, w, -w, 0;
  Eigen::Matrix2d e;
  CHECK(matrix_exponential<2>(m, e).ok());
  DOUBLES_EQUAL(std::cos(w), e(0, 0), 1e-13);
  DOUBLES_EQUAL(std::sin(w), e(0, 1), 1e-13);
  DOUBLES_EQUAL(-std::sin(w), e(1, 0), 1e-13);
}

TEST(MatrixExponential, DiagonalGivesScalarExponentials) {
  const Eigen::Vector4d d(-6.57, 0.0, 1.5, -0.25);
  Eigen::Matrix4d e;
  CHECK(matrix_exponential<4>(Eigen::Matrix4d(d.asDiagonal()), e).ok());
  for (int i = 0; i < 4; ++i) DOUBLES_EQUAL(std::exp(d(i)), e(i, i), 1e-14 * std::exp(d(i)));
}

TEST(MatrixExponential, ZeroOrderHoldOfDoubleIntegrator) {
  // x'' = u: Ad = [[1, T], [0, 1]], bd = [T^2/2, T].
  Eigen::Matrix2d a;
  a << 0, 1, 0, 0;
  DiscreteModel<2> d;
  CHECK(discretise_zoh<2>(a, Eigen::Vector2d(0, 1), 0.02, d).ok());
  DOUBLES_EQUAL(0.02, d.ad(0, 1), 1e-15);
  DOUBLES_EQUAL(1.0, d.ad(1, 1), 1e-15);
  DOUBLES_EQUAL(0.0002, d.bd(0), 1e-16);
  DOUBLES_EQUAL(0.02, d.bd(1), 1e-15);
}

TEST(MatrixExponential, ZeroOrderHoldOfFirstOrderLag) {
  // x' = -x/tau + u/tau: ad = e^(-T/tau), bd = 1 - e^(-T/tau).
  Eigen::Matrix<double, 1, 1> a;
  a(0, 0) = -1.0 / 0.3;
  DiscreteModel<1> d;
  CHECK(discretise_zoh<1>(a, Eigen::Matrix<double, 1, 1>(1.0 / 0.3), 0.1, d).ok());
  DOUBLES_EQUAL(std::exp(-0.1 / 0.3), d.ad(0, 0), 1e-15);
  DOUBLES_EQUAL(1.0 - std::exp(-0.1 / 0.3), d.bd(0), 1e-15);
}

TEST(MatrixExponential, BadPeriodIsRejected) {
  DiscreteModel<2> d;
  CHECK(discretise_zoh<2>(Eigen::Matrix2d::Zero(), Eigen::Vector2d(0, 1), 0.0, d).code ==
        DesignError::bad_argument);
}
