#include <array>
#include <string>

#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/socketcan/socketcan_port.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal;
using divepilot::hal::socketcan::OpenStatus;
using divepilot::hal::socketcan::SocketCanPort;

TEST_GROUP(SocketCanOpen) {
  memory::LockstepClock clock;
};

// Runs anywhere: on a kernel without CAN (our build machines) the first failure is the socket, on
// one with CAN it is the missing interface. Either way: one line, naming the interface, saying
// what to do; and a port that was not opened refuses to send or receive without crashing.
TEST(SocketCanOpen, MissingInterfaceOrMissingCanGivesOneClearLine) {
  SocketCanPort port{clock};
  const OpenStatus s = port.open("dpnosuch0", {});
  CHECK(s == OpenStatus::kNoSuchInterface || s == OpenStatus::kNoCanSupport);
  const std::string text = port.error_text();
  CHECK_TEXT(text.rfind("dpnosuch0: ", 0) == 0, text.c_str());
  CHECK_TEXT(text.find('\n') == std::string::npos, text.c_str());
  CHECK_TEXT(text.find("tools/with-vcan") != std::string::npos, text.c_str());
  if (s == OpenStatus::kNoSuchInterface) {
    CHECK_TEXT(text.find("ip link add dev dpnosuch0 type vcan") != std::string::npos, text.c_str());
  } else {
    CHECK_TEXT(text.find("no CAN support") != std::string::npos, text.c_str());
  }
  CHECK_FALSE(port.is_open());
  CanFrame f{};
  f.id = 0x100;
  ENUMS_EQUAL_INT(SendStatus::kError, port.send(f));
  ENUMS_EQUAL_INT(ReceiveStatus::kError, port.receive(f, clock.now()));
  ENUMS_EQUAL_INT(BusState::kLinkDown, port.state());
}

TEST(SocketCanOpen, OverlongInterfaceNameIsRejectedWithoutTouchingTheKernel) {
  SocketCanPort port{clock};
  ENUMS_EQUAL_INT(OpenStatus::kNoSuchInterface, port.open("a_name_longer_than_15", {}));
  CHECK(std::string(port.error_text()).find("a_name_longer_than_15: not a valid interface name") == 0);
}
