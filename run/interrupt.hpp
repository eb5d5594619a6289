// SPDX-License-Identifier: MIT
#pragma once
// Stopping a run cleanly. SIGTERM (what Slurm sends at preemption and ahead
// of a time limit) and SIGINT (Ctrl-C) ask the run to stop after its current
// step: the shear writes a checkpoint that `--resume` continues from, and
// the command exits with kInterruptedExit.

#include <csignal>
#include <stdexcept>
#include <string>

namespace ovaldem::run {

// The exit status of a run stopped by a signal with its checkpoint written
// (sysexits' EX_TEMPFAIL: try again, and it goes on).
inline constexpr int kInterruptedExit = 75;

// Installs the handlers (once; later calls do nothing).
void catch_stop_signals();
// The signal that asked the run to stop, or 0.
int stop_signal();

// Asks a run to stop after its current step, as a signal would, for a
// caller's own reason (stop_signal() then says kStopRequest).
inline constexpr int kStopRequest = -1;
void request_stop();

// For a caller that keeps handlers of its own (the Python module, whose
// interpreter has its SIGINT): while it lives, SIGINT and SIGTERM ask the
// run to stop, and no stop is pending when it starts; the handlers before
// it come back when it ends.
class StopSignalScope {
 public:
  StopSignalScope();
  ~StopSignalScope();
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// Thrown by a run that stopped on a signal (after its checkpoint).
struct Interrupted : std::runtime_error {
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

// "SIGTERM", "SIGINT" or "signal N".
std::string signal_name(int signal);

}  // namespace ovaldem::run
