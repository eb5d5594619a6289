// ovaldem: 2D distinct element analysis of sand with circular and oval
// elements. Thin front end: parse, wire, report.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "apps/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ovaldem " OVALDEM_VERSION
               " - 2D distinct element analysis of sand with circular and oval elements"};
  app.set_version_flag("--version", "ovaldem " OVALDEM_VERSION);
  app.require_subcommand(1);

  ovaldem::app::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand(
      "demo", "Built-in default case: free fall of the paper's 1000 disks; prints a summary");
  demo_cmd->add_option("--count", demo.count, "number of elements")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  demo_cmd->add_option("--seed", demo.seed, "random seed")->capture_default_str();
  demo_cmd->add_option("--max-time", demo.max_time, "simulated time limit [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo_cmd->add_option("--settled-ke", demo.settled_ke,
                       "settled when the kinetic energy per element falls below this [J]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  try {
    if (demo_cmd->parsed()) return ovaldem::app::run_demo(demo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ovaldem: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
