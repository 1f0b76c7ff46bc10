#include "rcmsim/app/interrupt.hpp"

#include <signal.h>

#include <cstring>

namespace rcmsim::app {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void onInterrupt(int signo) { g_signal.store(signo, std::memory_order_relaxed); }

}  // namespace

void installInterruptHandlers() {
  g_signal.store(0, std::memory_order_relaxed);  // a fresh request per command
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // blocking reads and writes resume; the loop polls the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

const std::atomic<int>* interruptFlag() { return &g_signal; }

int interruptSignal() { return g_signal.load(std::memory_order_relaxed); }

int interruptExitCode() { return 128 + interruptSignal(); }

bool interrupted() { return interruptSignal() != 0; }

}  // namespace rcmsim::app
