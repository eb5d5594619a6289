// SPDX-License-Identifier: MIT
// `ovaldem reference TABLE`: the manual's tables of every case-file key, every
// series.csv column and every summary.json key, as Markdown, made from the
// code that reads and writes them (run/reference.hpp). The manual's build
// (docs/conf.py) includes what this prints, so the tables cannot fall behind.

#include <cstdio>
#include <memory>
#include <string>

#include "apps/cli/command.hpp"
#include "run/reference.hpp"

namespace ovaldem::cli {

Command reference_command() {
  return {
      "reference", "Print a table of the manual: case-keys, series-columns or summary-keys (Markdown)",
      [](CLI::App& cmd) {
        auto table = std::make_shared<std::string>();
        cmd.add_option("table", *table, "the table")->required()->check(CLI::IsMember(run::reference_table_names()));
        return [table] {
          std::fputs(run::reference_table(*table).c_str(), stdout);
          return 0;
        };
      },
      false};
}

}  // namespace ovaldem::cli
