// SPDX-License-Identifier: MIT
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
#include "run/progress.hpp"
#include "solver/provenance.hpp"

namespace {

// The exit status of a usage error (an unknown command or flag, a bad or
// missing value), as sysexits' EX_USAGE is for BSD and 2 for GNU tools.
constexpr int kUsageExit = 2;

// The first word that is not an option, when it names no command (CLI11
// reports it as "A subcommand is required" or not at all).
const char* unknown_command(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    if (argv[k][0] == '-') continue;  // the top level's options take no values
    for (const ovaldem::cli::Command& c : ovaldem::cli::command_table())
      if (std::string(argv[k]) == c.name) return nullptr;
    return argv[k];
  }
  return nullptr;
}

// --parse-only (hidden): check a command line against the option tables and
// run nothing (tests/cli/doc_commands.py checks the docs' command lines so).
// The checks that files exist are off: a line in the manual reads what an
// earlier line writes.
bool parse_only(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (std::string(argv[k]) == "--parse-only") return true;
  return false;
}

void skip_existence_checks(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({}))
    for (CLI::Option* o : sub->get_options())
      for (int k = 0;; ++k) {
        CLI::Validator* v = nullptr;
        try {
          v = o->get_validator(k);
        } catch (const CLI::OptionNotFound&) {
          break;
        }
        const std::string what = v->get_description();  // CLI11 2.1 names its existence checks so
        if (what == "FILE" || what == "DIR" || what == "PATH(existing)") v->active(false);
      }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ovaldem::cli;
  namespace run = ovaldem::run;
  // A file-size limit (ulimit -f) would kill us with SIGXFSZ mid-write and
  // leave no word; ignored, the write fails with EFBIG and the writer names
  // the file, as for a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"ovaldem " OVALDEM_VERSION " - 2D distinct element analysis of sand with circular and oval elements"};
  app.set_version_flag("--version", ovaldem::solver::provenance_line());
  app.add_flag("-q,--quiet", run::quiet_console(),
               "No progress and no notes on stderr (results and errors still print)");
  bool only_parse = parse_only(argc, argv);
  app.add_flag("--parse-only", only_parse, "Check the command line and run nothing")->group("");
  app.fallthrough();  // --quiet after the command too
  app.footer(
      "Exit status:\n"
      "  0   done\n"
      "  1   an error: bad input (named by file, line and key), a file that cannot be read or written,\n"
      "      a run that blew up numerically\n"
      "  2   a usage error: an unknown command or flag, a bad or missing value\n"
      "  75  stopped by SIGTERM or Ctrl-C, with a checkpoint written (--resume goes on)\n"
      "\n"
      "Progress and notes go to stderr, results to stdout. `ovaldem COMMAND --help` for a command's options.");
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
  if (const char* unknown = unknown_command(argc, argv)) {
    std::string names;
    for (const Command& c : command_table()) names += std::string(names.empty() ? "" : ", ") + c.name;
    std::fprintf(stderr, "ovaldem: error: unknown command '%s' (the commands: %s)\n", unknown, names.c_str());
    return kUsageExit;
  }
  if (only_parse) skip_existence_checks(app);
  try {
    app.parse(argc, argv);
    if (only_parse) return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line that names the option, as every other error ("ovaldem: error: ...").
    std::fprintf(stderr, "ovaldem: error: %s (see --help)\n", e.what());
    return kUsageExit;
  }
  for (const Chosen& c : commands) {
    if (!c.app->parsed()) continue;
    if (c.command->catches_stop_signals) run::catch_stop_signals();
    try {
      return c.run();
    } catch (const run::Interrupted& e) {
      std::fprintf(stderr, "ovaldem: stopped: %s\n", e.what());
      return run::kInterruptedExit;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ovaldem: error: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
