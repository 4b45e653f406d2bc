#include <Eigen/Core>

#include "core/left_null_vector.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

TEST_GROUP(LeftNullVector){};

TEST(LeftNullVector, Cristi1990SlidingSurfaceMatrix) {
  // A_c of Cristi1990 sec. VI: rows [-0.52, -0.0675, 0], [1, 0, 0], [0, -6, 0]. By hand: s2 = 0.52 s1,
  // s3 = -0.0675 s1 / 6 = -0.01125 s1.
  Eigen::Matrix3d ac;
  ac << -0.52, -0.0675, 0.0, 1.0, 0.0, 0.0, 0.0, -6.0, 0.0;
  Eigen::Vector3d s;
  CHECK(left_null_vector<3>(ac, s).ok());
  DOUBLES_EQUAL(1.0, s.norm(), 1e-12);
  s /= s(0);
  DOUBLES_EQUAL(0.52, s(1), 1e-12);
  DOUBLES_EQUAL(-0.01125, s(2), 1e-12);
  CHECK((s.transpose() * ac).norm() < 1e-12);
}

TEST(LeftNullVector, FourByFour) {
  Eigen::Matrix4d m;
  m << 1, 2, 3, 4, 0, 1, 0, 1, 2, 0, 1, 0, 0, 0, 0, 0;
  m.row(3) = m.row(0) - 2.0 * m.row(1) + 0.5 * m.row(2);  // rank 3, s = [1, -2, 0.5, -1]
  Eigen::Vector4d s;
  CHECK(left_null_vector<4>(m, s).ok());
  s /= s(0);
  DOUBLES_EQUAL(-2.0, s(1), 1e-12);
  DOUBLES_EQUAL(0.5, s(2), 1e-12);
  DOUBLES_EQUAL(-1.0, s(3), 1e-12);
}

TEST(LeftNullVector, FullRankIsRejected) {
  Eigen::Vector3d s;
  CHECK(left_null_vector<3>(Eigen::Matrix3d::Identity(), s).code == DesignError::rank_not_deficient);
}

TEST(LeftNullVector, RankTwoDeficiencyIsRejected) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m(0, 0) = 1.0;
  Eigen::Vector3d s;
  CHECK(left_null_vector<3>(m, s).code == DesignError::rank_too_low);
}
