#include <cmath>

#include <Eigen/Core>

#include "core/rls.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

TEST_GROUP(Rls){};

TEST(Rls, NoiseFreeRegressionConvergesToTruth) {
  RlsConfig<2> cfg;
  cfg.forgetting = 1.0;
  cfg.initial_covariance = 1e6;  // the prior theta = 0 biases the estimate by ~ 1/(p0 sum phi^2)
  cfg.trace_ceiling = 1e7;
  Rls<2> rls(cfg);
  const Eigen::Vector2d truth(0.8, -1.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d phi(std::sin(0.3 * k), std::cos(0.7 * k));
    CHECK(rls.update(phi, phi.dot(truth)));
  }
  DOUBLES_EQUAL(0.8, rls.estimate()(0), 1e-6);
  DOUBLES_EQUAL(-1.5, rls.estimate()(1), 1e-6);
  CHECK(rls.persistently_excited());
}

TEST(Rls, ZeroExcitationKeepsCovarianceUnderCeiling) {
  RlsConfig<2> cfg;
  cfg.forgetting = 0.95;  // unbounded P would grow like 0.95^-k: 1e22 after 1000 steps
  cfg.initial_covariance = 10.0;
  cfg.trace_ceiling = 100.0;
  Rls<2> rls(cfg, Eigen::Vector2d(0.3, 0.4));
  for (int k = 0; k < 1000; ++k) rls.update(Eigen::Vector2d::Zero(), 0.0);
  CHECK(rls.covariance().trace() <= 100.0 * (1.0 + 1e-12));
  CHECK(!rls.persistently_excited());
  DOUBLES_EQUAL(0.3, rls.estimate()(0), 0.0);  // nothing to learn from: estimate unchanged
}

TEST(Rls, EstimateIsProjectedIntoBox) {
  RlsConfig<1> cfg;
  cfg.lower(0) = -1.0;
  cfg.upper(0) = 1.0;
  Rls<1> rls(cfg);
  for (int k = 0; k < 20; ++k) rls.update(Eigen::Matrix<double, 1, 1>(1.0), 5.0);
  DOUBLES_EQUAL(1.0, rls.estimate()(0), 0.0);
}

TEST(Rls, NonFiniteSampleIsRejected) {
  Rls<1> rls(RlsConfig<1>{});
  CHECK(!rls.update(Eigen::Matrix<double, 1, 1>(std::nan("")), 1.0));
  DOUBLES_EQUAL(0.0, rls.estimate()(0), 0.0);
}
