#include <cmath>
#include <limits>

#include "guidance/command_generator.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::guidance::CommandGenerator;
using divepilot::guidance::CommandGeneratorConfig;

namespace {

// Unit step response of lambda^4/(s+lambda)^4 and its derivatives (repeated-pole inverse
// Laplace transform): y = 1 - e^-x (1 + x + x^2/2 + x^3/6), x = lambda t;
// y' = lambda x^3 e^-x / 6; y'' = lambda^2 e^-x (x^2/2 - x^3/6); y''' = lambda^3 e^-x (x - x^2 + x^3/6).
struct Closed {
  double y, dy, ddy, dddy;
};
Closed closed_form(double lambda, double t) {
  const double x = lambda * t;
  const double e = std::exp(-x);
  return {1.0 - e * (1.0 + x + x * x / 2.0 + x * x * x / 6.0), lambda * x * x * x * e / 6.0,
          lambda * lambda * e * (x * x / 2.0 - x * x * x / 6.0),
          lambda * lambda * lambda * e * (x - x * x + x * x * x / 6.0)};
}

}  // namespace

TEST_GROUP(CommandGenerator){};

TEST(CommandGenerator, UnlimitedStepMatchesTheClosedFormAndItsDerivatives) {
  CommandGenerator g;
  const double lambda = 0.3, period = 0.02, from = 10.0, to = 15.0;
  CHECK(g.init({lambda, 0.0, period}, from).ok());
  for (int k = 1; k <= 3000; ++k) {
    const auto& r = g.step(to);
    const Closed c = closed_form(lambda, k * period);
    DOUBLES_EQUAL(from + (to - from) * c.y, r.z_m, 1e-9);
    DOUBLES_EQUAL((to - from) * c.dy, r.rate_m_s, 1e-9);
    DOUBLES_EQUAL((to - from) * c.ddy, r.accel_m_s2, 1e-9);
    DOUBLES_EQUAL((to - from) * c.dddy, r.jerk_m_s3, 1e-9);
  }
}

TEST(CommandGenerator, RateLimitHoldsForTheReferenceAndTheFinalValueIsReached) {
  CommandGenerator g;
  const double max_rate = 0.25;
  CHECK(g.init({0.5, max_rate, 0.02}, 2.0).ok());
  double peak_rate = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const auto& r = g.step(25.0);
    peak_rate = std::fmax(peak_rate, std::fabs(r.rate_m_s));
  }
  CHECK(peak_rate <= max_rate * (1.0 + 1e-9));
  CHECK(peak_rate > 0.99 * max_rate);  // the long ramp does reach the limit
  DOUBLES_EQUAL(25.0, g.reference().z_m, 1e-9);
}

// The limit follows the vehicle's speed: raised mid-ramp, the ramp goes on at the new rate from
// the value reached (no jump), and the reference's rate settles at the new limit.
TEST(CommandGenerator, ARaisedRateLimitTakesOverMidRampWithoutAJump) {
  CommandGenerator g;
  const double period = 0.02;
  CHECK(g.init({1.0, 0.3, period}, 10.0).ok());
  for (int k = 0; k < 1000; ++k) (void)g.step(40.0);  // 20 s at 0.3 m/s
  const double before = g.reference().z_m;
  DOUBLES_EQUAL(0.3, g.reference().rate_m_s, 1e-6);
  g.set_max_rate(0.53);
  const double after = g.step(40.0).z_m;
  CHECK(std::fabs(after - before) < 0.53 * period);  // a step's worth at most
  double peak = 0.0;
  for (int k = 0; k < 1500; ++k) peak = std::fmax(peak, g.step(40.0).rate_m_s);  // 30 s more
  CHECK(peak <= 0.53 * (1.0 + 1e-9));
  DOUBLES_EQUAL(0.53, peak, 1e-3);
  for (int k = 0; k < 5000; ++k) (void)g.step(40.0);
  DOUBLES_EQUAL(40.0, g.reference().z_m, 1e-9);
}

TEST(CommandGenerator, ConstantCommandAtTheStartDepthStaysAtRest) {
  CommandGenerator g;
  CHECK(g.init({0.2, 0.5, 0.02}, 7.5).ok());
  for (int k = 0; k < 500; ++k) g.step(7.5);
  DOUBLES_EQUAL(7.5, g.reference().z_m, 1e-12);
  DOUBLES_EQUAL(0.0, g.reference().rate_m_s, 1e-12);
}

TEST(CommandGenerator, NonFiniteCommandHoldsTheLastCommand) {
  CommandGenerator g;
  CHECK(g.init({0.2, 0.0, 0.02}, 0.0).ok());
  for (int k = 0; k < 100; ++k) g.step(1.0);
  const double before = g.reference().z_m;
  g.step(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::isfinite(g.reference().z_m));
  CHECK(g.reference().z_m > before);  // still heading for 1.0
}

TEST(CommandGenerator, BadConfigurationIsRefused) {
  CommandGenerator g;
  CHECK_FALSE(g.init({0.0, 0.5, 0.02}, 0.0).ok());
  CHECK_FALSE(g.init({0.2, 0.5, 0.0}, 0.0).ok());
  CHECK_FALSE(g.init({0.2, 0.5, 0.02}, std::numeric_limits<double>::infinity()).ok());
}
