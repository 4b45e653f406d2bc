#include "divepilot/hal/can/bus_load.hpp"
#include "divepilot/hal/can/message_set.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal::can;

TEST_GROUP(BusLoad){};

// Davis et al. (2007): 11-bit frame, worst case stuffing: 8 bytes -> 135 bits, 0 bytes -> 55 bits.
TEST(BusLoad, WorstCaseFrameLengths) {
  UNSIGNED_LONGS_EQUAL(55, worst_case_frame_bits(0));
  UNSIGNED_LONGS_EQUAL(65, worst_case_frame_bits(1));
  UNSIGNED_LONGS_EQUAL(75, worst_case_frame_bits(2));
  UNSIGNED_LONGS_EQUAL(135, worst_case_frame_bits(8));
}

// The total is the sum of what each periodic frame contributes, recomputed here by hand from the
// table's layout: 12 frames every cycle (SYNC 1 B, status 8, health 8, pressure 7, attitude 7,
// servo 5+4, thruster 5+4, two sounders 4+4, speed log 3) and the 10 Hz and 1 Hz frames (nine
// heartbeats): 50 * 1260 + 1250 + 1050 + 585 = 65 885 bit/s = 13.2 % of 500 kbit/s.
TEST(BusLoad, TotalAt500kbitAnd50HzMatchesAHandCount) {
  const double per_cycle_bits = 65 + 135 + 135 + 125 + 125 + 105 + 95 + 105 + 95 + 95 + 95 + 85;  // 12 frames
  const double fixed_bits = 10 * 125 /*setpoint 7 B*/ + 10 * 105 /*mode 5 B*/ + 9 * 65 /*heartbeats*/;
  const BusLoad load = message_set_bus_load(500'000, 50);
  DOUBLES_EQUAL(50 * per_cycle_bits + fixed_bits, load.bits_per_second, 1e-9);
  DOUBLES_EQUAL(65'885, load.bits_per_second, 1e-9);
  DOUBLES_EQUAL(load.bits_per_second / 500'000, load.utilisation, 1e-12);
  DOUBLES_EQUAL(50 * 12 + 10 + 10 + 9, load.frames_per_second, 1e-9);
  CHECK(load.utilisation < 0.15);  // the budget: well under a third of the bus, room for retries
}

TEST(BusLoad, ScalesWithTheCycleRate) {
  const BusLoad a = message_set_bus_load(500'000, 50);
  const BusLoad b = message_set_bus_load(500'000, 100);
  CHECK(b.bits_per_second > a.bits_per_second);
  DOUBLES_EQUAL(a.utilisation * 2, message_set_bus_load(250'000, 50).utilisation, 1e-12);
}

// The autopilot's EMCYs are event frames, bounded by the app to 2 per cycle (firmware/app/
// emcy_scheduler.hpp): at 50 Hz that is at most 100 frames/s * 135 bits = 13 500 bit/s, 2.7 % of
// the bus on top of the periodic load: 79 385 bit/s = 15.9 % in the worst case.
TEST(BusLoad, WorstCaseEmcyBurstStaysInsideTheBudget) {
  const BusLoad load = message_set_bus_load(500'000, 50);
  const double emcy_bits = 2 * 50 * worst_case_frame_bits(8);
  DOUBLES_EQUAL(13'500, emcy_bits, 0.0);
  DOUBLES_EQUAL(0.15877, (load.bits_per_second + emcy_bits) / 500'000, 1e-9);
}
