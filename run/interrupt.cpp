// SPDX-License-Identifier: MIT
#include "run/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace ovaldem::run {

namespace {

std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler stores into it");

extern "C" void on_stop_signal(int signal) { g_stop.store(signal, std::memory_order_relaxed); }

// SIGTERM and SIGINT to on_stop_signal; the handlers before into `old_*`.
void install(struct sigaction* old_int, struct sigaction* old_term) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, old_int);
  sigaction(SIGTERM, &action, old_term);
}

}  // namespace

void catch_stop_signals() {
  static const bool installed = [] {
    install(nullptr, nullptr);
    return true;
  }();
  (void)installed;
}

int stop_signal() { return g_stop.load(std::memory_order_relaxed); }

void request_stop() { g_stop.store(kStopRequest, std::memory_order_relaxed); }

StopSignalScope::StopSignalScope() {
  g_stop.store(0, std::memory_order_relaxed);
  install(&old_int_, &old_term_);
}

StopSignalScope::~StopSignalScope() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  g_stop.store(0, std::memory_order_relaxed);
}

std::string signal_name(int signal) {
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGINT) return "SIGINT";
  if (signal == kStopRequest) return "a stop request";
  return "signal " + std::to_string(signal);
}

}  // namespace ovaldem::run
