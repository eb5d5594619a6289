// SPDX-License-Identifier: MIT
#pragma once
// A point of a study run in this process, and the specimen points that
// prepare alike share (out/<study>/specimens/<key>/).

#include <filesystem>

namespace ovaldem::run {

struct Case;
// Where the points of a study in `out` keep the specimen of a case.
std::filesystem::path shared_specimen_dir(const std::filesystem::path& out, const Case& c);

// Runs the point in `dir` in this process (`ovaldem point DIR`), resuming
// whatever it left, with the markers kept: the executors' unit of work.
// Points whose cases prepare alike (case_file.hpp: preparation_key) share
// one specimen, in DIR/../specimens/<key>/: the first point to need it
// prepares it (holding a lock file there), the others wait and copy it
// (a density search of several preparations is done once per specimen,
// not once per point). Rethrows the run's error after writing it to
// error.txt.
void run_point(const std::filesystem::path& dir, int threads);

}  // namespace ovaldem::run
