#include <cmath>
#include <limits>

#include "core/saturation.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

TEST_GROUP(Saturation){};

TEST(Saturation, ClampKeepsInsideAndClipsOutside) {
  DOUBLES_EQUAL(0.3, clamp(0.3, -0.4, 0.4), 0.0);
  DOUBLES_EQUAL(0.4, clamp(1.0, -0.4, 0.4), 0.0);
  DOUBLES_EQUAL(-0.4, clamp(-7.0, -0.4, 0.4), 0.0);
}

TEST(Saturation, NanNeverPassesThrough) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DOUBLES_EQUAL(-0.4, saturate(nan, 0.4), 0.0);
}

TEST(Saturation, SatsgnIsLinearInsideTheBoundaryLayer) {
  DOUBLES_EQUAL(0.5, satsgn(0.2, 0.4), 1e-15);
  DOUBLES_EQUAL(-0.25, satsgn(-0.1, 0.4), 1e-15);
  DOUBLES_EQUAL(1.0, satsgn(0.4, 0.4), 1e-15);
  DOUBLES_EQUAL(1.0, satsgn(3.0, 0.4), 0.0);
  DOUBLES_EQUAL(-1.0, satsgn(-3.0, 0.4), 0.0);
}

TEST(Saturation, SatsgnWithoutBoundaryLayerIsSign) {
  DOUBLES_EQUAL(1.0, satsgn(1e-12, 0.0), 0.0);
  DOUBLES_EQUAL(-1.0, satsgn(-1e-12, 0.0), 0.0);
  DOUBLES_EQUAL(0.0, satsgn(0.0, 0.0), 0.0);
}
