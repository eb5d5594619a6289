// SPDX-License-Identifier: MIT
#pragma once
// Study files (TOML): many runs of one base case, each a point of a grid
// (or a zip) of case keys and their values. See apps/studies/*.toml.
//
//   name = "shape"
//   base = "monotonic-oval"     # a compiled-in case, or a case file (relative to the study)
//   combine = "grid"            # every combination; "zip": the i-th values together
//   threads_per_run = 1         # solver threads of each run (the result does not depend on it)
//   compare = "elements.flatness=1.0,0.5"  # what `ovaldem sweep STUDY --compare` compares
//   [set]                       # keys every point shares
//   "output.state_every_strain" = 0.05
//   [axes]                      # a case key and its values; the first varies slowest
//   "elements.flatness" = [1.0, 0.8, 0.65, 0.5, 0.4, 0.3]
//   seed = [1, 2, 3]
//
// Every point's case is built and checked when the study is read, so an
// unknown key or a value out of range is refused, naming the study file,
// the line and the key, before anything runs.

#include <string>
#include <utility>
#include <vector>

namespace ovaldem::run {

struct StudyPoint {
  std::string name;                                             // its directory: "flatness-0.8_seed-2"
  std::vector<std::pair<std::string, std::string>> parameters;  // key, value as written
  std::string case_text;                                        // the point's whole case (TOML), as its run gets it
};

struct Study {
  std::string name, description, path;
  std::string base;               // as written: a compiled-in case's name or a path
  std::vector<std::string> axes;  // the case keys varied, in the file's order
  int threads_per_run = 1;
  std::string compare;  // KEY=A,B for `sweep --compare` without one; "" none
  std::vector<StudyPoint> points;
  const StudyPoint* find(const std::string& point) const;
};

// Throws CaseError (case_file.hpp) with a one-line "file:line: key: what"
// message (a file that cannot be read: std::runtime_error).
Study load_study(const std::string& path);
// Whether `path` reads as a study file (TOML with [axes]) rather than a case.
bool is_study_file(const std::string& path);

}  // namespace ovaldem::run
