// The recording signal handler and its polls (see interrupt.h).
#include "cac/base/interrupt.h"

#include <atomic>
#include <csignal>

namespace cac {

namespace {

// Written by the handler, read by any thread: lock-free, so async-signal-safe.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

constexpr int kSignalExitBase = 128;  // the shell's convention: exit code 128 + signal

extern "C" void record_signal(int sig) { g_signal.store(sig, std::memory_order_relaxed); }

}  // namespace

Interrupted::Interrupted(int signal)
    : signal_(signal),
      what_(std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM")) {}

int Interrupted::exit_code() const { return kSignalExitBase + signal_; }

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = record_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return g_signal.load(std::memory_order_relaxed); }

void throw_if_interrupted() {
  if (const int sig = interrupt_signal(); sig != 0) throw Interrupted(sig);
}

}  // namespace cac
