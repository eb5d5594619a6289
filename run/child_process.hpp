// SPDX-License-Identifier: MIT
#pragma once
// Other ovaldem processes started by this one: the local executor's points
// (`ovaldem point DIR`) and the viewer's actions on a study (`ovaldem sweep`).

#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

namespace ovaldem::run {

// The running ovaldem executable (/proc/self/exe); throws std::runtime_error
// when it cannot be found.
std::string self_executable();

// Starts args[0] with `args`, its standard output and error appended to
// `log`, and returns its pid; throws std::runtime_error naming the program
// when it cannot start.
pid_t spawn_logged(const std::vector<std::string>& args, const std::filesystem::path& log);

}  // namespace ovaldem::run
