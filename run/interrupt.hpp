#pragma once
// Stopping a run cleanly. SIGTERM (what Slurm sends at preemption and ahead
// of a time limit) and SIGINT (Ctrl-C) ask the run to stop after its current
// step: the shear writes a checkpoint that `--resume` continues from, and
// the command exits with kInterruptedExit.

#include <stdexcept>
#include <string>

namespace ovaldem::app {

// The exit status of a run stopped by a signal with its checkpoint written
// (sysexits' EX_TEMPFAIL: try again, and it goes on).
inline constexpr int kInterruptedExit = 75;

// Installs the handlers (once; later calls do nothing).
void catch_stop_signals();
// The signal that asked the run to stop, or 0.
int stop_signal();

// Thrown by a run that stopped on a signal (after its checkpoint).
struct Interrupted : std::runtime_error {
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

// "SIGTERM", "SIGINT" or "signal N".
std::string signal_name(int signal);

}  // namespace ovaldem::app
