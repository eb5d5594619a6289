// SPDX-License-Identifier: MIT
#pragma once
// States to ParaView, OVITO or pandas files (export/formats.hpp), as
// `ovaldem export` and Python's export() write them.

#include <cstddef>
#include <string>

namespace ovaldem::run {

struct ExportOptions {
  std::string input;  // a state file or a directory of them
  std::string format = "vtk", out;
};
// The same without a word: the number of states written.
std::size_t export_states(const ExportOptions& options);

}  // namespace ovaldem::run
