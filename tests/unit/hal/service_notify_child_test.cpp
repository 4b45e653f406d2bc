// The readiness wait when the supervised process exits instead of becoming ready. It forks, so it
// runs natively only: a forked child under qemu-aarch64 7.2 (Debian 12) spins after
// set_robust_list and never reaches _exit (seen with a bare fork()/_exit() program too).
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "divepilot/hal/posix/service_notify.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::hal::posix::ReadinessListener;
using namespace std::chrono_literals;

TEST_GROUP(ServiceNotifyChild){};

TEST(ServiceNotifyChild, AChildThatExitsBeforeItIsReadyEndsTheWaitAtOnce) {
  ReadinessListener l;
  std::string error;
  CHECK_TEXT(l.open(error), error.c_str());
  const pid_t pid = fork();
  if (pid == 0) _exit(3);
  // Well before the 60 s deadline: the child's exit ends the wait.
  const auto t0 = std::chrono::steady_clock::now();
  ENUMS_EQUAL_INT(ReadinessListener::Wait::kExited, l.wait_ready(60s, pid));
  CHECK(std::chrono::steady_clock::now() - t0 < 50s);
  int status = 0;
  LONGS_EQUAL(pid, waitpid(pid, &status, 0));  // not reaped by the wait: the status is still ours
  LONGS_EQUAL(3, WEXITSTATUS(status));
}
