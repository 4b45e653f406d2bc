#include "app/shutdown_signal.hpp"

#include <csignal>

namespace divepilot::app {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_shutdown_signal(int signo) { g_signal = signo; }

}  // namespace

void install_shutdown_handlers() noexcept {
  struct sigaction sa {};
  sa.sa_handler = on_shutdown_signal;
  sigemptyset(&sa.sa_mask);
  // No SA_RESTART, but the clock's sleep and the CAN receive retry on EINTR up to their own
  // deadline, so the loop sees the flag at the end of the present cycle (in lockstep, at most
  // app.lockstep_wait_s later).
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

bool shutdown_requested() noexcept { return g_signal != 0; }

int shutdown_signal() noexcept { return static_cast<int>(g_signal); }

}  // namespace divepilot::app
