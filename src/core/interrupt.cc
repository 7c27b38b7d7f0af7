#include "sixdof/core/interrupt.h"

#include <atomic>
#include <csignal>

namespace sixdof {
namespace {

std::atomic<int> g_signal{0};  // lock-free: safe to store from a signal handler

void OnSignal(int signal) {
  if (g_signal.load() != 0) {  // the second one: the default action, now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_signal.store(signal);
}

}  // namespace

void InstallInterruptHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

bool InterruptRequested() { return g_signal.load(std::memory_order_relaxed) != 0; }

int InterruptSignal() { return g_signal.load(); }

void RequestInterrupt(int signal) { g_signal.store(signal); }

void ClearInterrupt() { g_signal.store(0); }

}  // namespace sixdof
