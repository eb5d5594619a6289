#pragma once
// The subcommands of the `ovaldem` executable. main.cpp parses the command
// line (CLI11, one translation unit: it is slow to compile) and calls these.

#include <cstdint>

namespace ovaldem::app {

struct DemoOptions {
  int count = 1000;
  std::uint64_t seed = 1;
  double max_time = 0.6;        // simulated seconds of free fall and settling
  double settled_ke = 1e-9;     // J per element
};

// The built-in default case: the paper's 1000 disks falling freely into the
// 8 cm periodic cell; prints packing fraction, coordination and wall time.
int run_demo(const DemoOptions& options);

}  // namespace ovaldem::app
