// The readiness notification (sd_notify protocol) both ways: what divepilot and divepilot-sim
// send, and what a harness (the vcan tests, divepilot-latency) listens for.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>

#include "divepilot/hal/posix/service_notify.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::hal::posix::notify_service;
using divepilot::hal::posix::NotifyStatus;
using divepilot::hal::posix::ReadinessListener;
using namespace std::chrono_literals;

TEST_GROUP(ServiceNotify) {
  void teardown() override { unsetenv("NOTIFY_SOCKET"); }
};

TEST(ServiceNotify, WithoutNotifySocketNothingIsSentAndNothingFails) {
  unsetenv("NOTIFY_SOCKET");
  ENUMS_EQUAL_INT(NotifyStatus::kNotSupervised, notify_service("READY=1").status);
  setenv("NOTIFY_SOCKET", "", 1);
  ENUMS_EQUAL_INT(NotifyStatus::kNotSupervised, notify_service("READY=1").status);
}

TEST(ServiceNotify, ReadyReachesTheListenerOnAnAbstractSocket) {
  ReadinessListener l;
  std::string error;
  CHECK_TEXT(l.open(error), error.c_str());
  CHECK(l.address().rfind("@divepilot-notify-", 0) == 0);
  setenv("NOTIFY_SOCKET", l.address().c_str(), 1);
  ENUMS_EQUAL_INT(NotifyStatus::kSent, notify_service("READY=1").status);
  ENUMS_EQUAL_INT(ReadinessListener::Wait::kReady, l.wait_ready(10s));
}

TEST(ServiceNotify, OnlyAReadyAssignmentCountsAndItMayComeWithOthers) {
  ReadinessListener l;
  std::string error;
  CHECK_TEXT(l.open(error), error.c_str());
  setenv("NOTIFY_SOCKET", l.address().c_str(), 1);
  ENUMS_EQUAL_INT(NotifyStatus::kSent, notify_service("STATUS=designing the laws").status);
  ENUMS_EQUAL_INT(NotifyStatus::kSent, notify_service("READY=10").status);
  // Nothing ready yet: the wait runs to its (short) deadline.
  ENUMS_EQUAL_INT(ReadinessListener::Wait::kTimeout, l.wait_ready(50ms));
  ENUMS_EQUAL_INT(NotifyStatus::kSent, notify_service("STATUS=flying\nREADY=1").status);
  ENUMS_EQUAL_INT(ReadinessListener::Wait::kReady, l.wait_ready(10s));
}

TEST(ServiceNotify, AFileSystemSocketWorksToo) {
  char dir[] = "/tmp/divepilot-notify-XXXXXX";
  CHECK(mkdtemp(dir) != nullptr);
  const std::string path = std::string(dir) + "/notify";
  const int fd = socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
  CHECK(bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ENUMS_EQUAL_INT(NotifyStatus::kSent, notify_service("READY=1").status);
  char buf[32] = {};
  const ssize_t n = recv(fd, buf, sizeof buf - 1, MSG_DONTWAIT);
  LONGS_EQUAL(7, n);
  STRCMP_EQUAL("READY=1", buf);
  close(fd);
  unlink(path.c_str());
  rmdir(dir);
}

TEST(ServiceNotify, NobodyListeningOrABadNameIsAnErrorThatNamesTheSocket) {
  setenv("NOTIFY_SOCKET", "@divepilot-notify-nobody-binds-this", 1);
  auto r = notify_service("READY=1");
  ENUMS_EQUAL_INT(NotifyStatus::kFailed, r.status);
  CHECK_TEXT(r.error_text.find("@divepilot-notify-nobody-binds-this") != std::string::npos, r.error_text.c_str());
  setenv("NOTIFY_SOCKET", ("/" + std::string(200, 'x')).c_str(), 1);  // longer than sun_path
  r = notify_service("READY=1");
  ENUMS_EQUAL_INT(NotifyStatus::kFailed, r.status);
  CHECK_TEXT(r.error_text.find("not a usable socket name") != std::string::npos, r.error_text.c_str());
}
