#include <cmath>

#include "physics/current.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;

TEST_GROUP(Current){};

TEST(Current, ConstantWithoutGaussMarkov) {
  CurrentConfig c;
  c.x_m_s = -0.3;
  c.z_m_s = 0.05;
  Current cur(c);
  cur.step(0.02);
  DOUBLES_EQUAL(-0.3, cur.x_m_s(), 0.0);
  DOUBLES_EQUAL(0.05, cur.z_m_s(), 0.0);
}

// Stationary first-order Gauss-Markov: sd σ and lag-1 correlation e^{−h/T}. T = 10 s, h = 0.1 s,
// 2e6 steps = 20 000 correlation times: sd known to ~1 %.
TEST(Current, GaussMarkovHasTheConfiguredSdAndCorrelation) {
  CurrentConfig c;
  c.gauss_markov_time_constant_s = 10.0;
  c.gauss_markov_sigma_m_s = 0.1;
  c.seed = 3;
  Current cur(c);
  double s2 = 0.0, s11 = 0.0, prev = 0.0;
  const int n = 2000000;
  for (int k = 0; k < n; ++k) {
    cur.step(0.1);
    s2 += cur.x_m_s() * cur.x_m_s();
    s11 += cur.x_m_s() * prev;
    prev = cur.x_m_s();
  }
  DOUBLES_EQUAL(0.1, std::sqrt(s2 / n), 0.003);
  DOUBLES_EQUAL(std::exp(-0.01), s11 / s2, 0.002);
}
