// ovaldem: 2D distinct element analysis of sand with circular and oval
// elements. A loop over the table of commands (apps/cli/command.hpp):
// each adds its options, the one chosen runs, and an error is one line.

#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli/command.hpp"
#include "run/interrupt.hpp"

int main(int argc, char** argv) {
  using namespace ovaldem::app;
  // A file-size limit (ulimit -f) would kill us with SIGXFSZ mid-write and
  // leave no word; ignored, the write fails with EFBIG and the writer names
  // the file, as for a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"ovaldem " OVALDEM_VERSION
               " - 2D distinct element analysis of sand with circular and oval elements"};
  app.set_version_flag("--version", "ovaldem " OVALDEM_VERSION);
  app.require_subcommand(1);
  struct Chosen {
    const Command* command;
    CLI::App* app;
    std::function<int()> run;
  };
  std::vector<Chosen> commands;
  for (const Command& c : command_table()) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    commands.push_back({&c, sub, c.define(*sub)});
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line that names the option, as every other error ("ovaldem: error: ...").
    std::fprintf(stderr, "ovaldem: error: %s (see --help)\n", e.what());
    return e.get_exit_code();
  }
  for (const Chosen& c : commands) {
    if (!c.app->parsed()) continue;
    if (c.command->catches_stop_signals) catch_stop_signals();
    try {
      return c.run();
    } catch (const Interrupted& e) {
      std::fprintf(stderr, "ovaldem: stopped: %s\n", e.what());
      return kInterruptedExit;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ovaldem: error: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
