// Outputs -> typed commands/status: values are fitted into the message table's ranges, so the
// codec never refuses a frame, and a non-finite command becomes the safe value.
#include <cmath>
#include <limits>

#include "app/output_frames.hpp"
#include "cycle/fault_id.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;

TEST_GROUP(OutputFrames){};

TEST(OutputFrames, CommandsPassThroughInsideTheirRange) {
  autopilot::Outputs o;
  o.plane_cmd_rad = -0.2345;
  o.thruster_cmd_rpm = 1234.0;
  DOUBLES_EQUAL(-0.2345, app::plane_command(o).angle_rad, 0.0);
  DOUBLES_EQUAL(1234.0, app::thruster_command(o).speed_rpm, 0.0);
}

TEST(OutputFrames, CommandsAreClampedToTheFrameRangeAndNanIsNeutral) {
  autopilot::Outputs o;
  o.plane_cmd_rad = 1.2;  // the table allows +-0.6 rad
  o.thruster_cmd_rpm = -9000.0;
  DOUBLES_EQUAL(0.6, app::plane_command(o).angle_rad, 0.0);
  DOUBLES_EQUAL(-3000.0, app::thruster_command(o).speed_rpm, 0.0);
  o.plane_cmd_rad = std::numeric_limits<double>::quiet_NaN();
  o.thruster_cmd_rpm = std::numeric_limits<double>::quiet_NaN();
  DOUBLES_EQUAL(0.0, app::plane_command(o).angle_rad, 0.0);
  DOUBLES_EQUAL(0.0, app::thruster_command(o).speed_rpm, 0.0);
}

TEST(OutputFrames, StatusCarriesModeFaultsCycleAndFittedMeasurements) {
  autopilot::Outputs o;
  o.mode = autopilot::Mode::surface;
  // Groups on the bus: depth (bit 0), servo (bit 2), bus (bit 7); the faults are in AUTOPILOT_HEALTH.
  o.faults = safety::bit(safety::FaultId::depth_stale) | safety::bit(safety::FaultId::depth_jump) |
             safety::bit(safety::FaultId::servo_jammed) | safety::bit(safety::FaultId::bus_off);
  o.depth_m = -0.4;   // above the surface: reported as 0
  o.pitch_rad = 0.25;
  o.altitude_m = 300.0;  // beyond the 127.5 m of the signal
  const hal::AutopilotStatus s = app::status_report(o, 0x1234);
  CHECK(s.mode == hal::AutopilotMode::kSurface);
  UNSIGNED_LONGS_EQUAL(0x085, s.faults);
  UNSIGNED_LONGS_EQUAL(0x34, s.cycle_counter);
  DOUBLES_EQUAL(0.0, s.depth_m, 0.0);
  DOUBLES_EQUAL(0.25, s.pitch_rad, 0.0);
  DOUBLES_EQUAL(127.5, s.altitude_m, 0.0);
}
