// SPDX-License-Identifier: MIT
#pragma once
// Case files (TOML): every parameter of a run in one file. Unknown or
// misspelt keys, missing sections and out-of-range values are refused with
// the file, the line and the key named. See apps/cases/*.toml.
//
// Units: SI (m, s, kg, N). Stresses are strings with a unit, "5.9 kPa",
// "0.06 kgf/cm2" or "5884 Pa", or plain numbers in Pa.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"

namespace ovaldem::run {

struct OutputParams {
  long sample_every = 500;          // steps between time-series rows
  double state_every_strain = 0.0;  // strain between state snapshots (0: none)
  // Wall time between checkpoints of a shear (checkpoint.state, what
  // --resume continues from after a kill; a stop signal writes one too).
  double checkpoint_minutes = 10.0;
  // The strain window of incremental fields (analysis/strain_window.hpp): of
  // a movie coloured by dux or drotation, and of the active band the
  // summary gives over the last third of a monotonic shear.
  double window = 0.02;
};

struct Case {
  std::string name, description, path;
  std::string text;  // the case file's TOML, as read (a run keeps a copy)
  // Threads that step the solver; 0: automatic (solver_threads). The
  // result does not depend on it.
  int threads = 0;
  solver::WorldParams world;
  solver::PreparationParams preparation;
  solver::ShearParams shear;
  OutputParams output;
};

// What is wrong with a case file or a study file (run/study_file.hpp: its
// keys are a case's and its own few), in one line naming file, line and key.
struct CaseError : std::runtime_error {
  explicit CaseError(const std::string& message, std::string key_ = "", std::string problem_ = "")
      : std::runtime_error(message), key(std::move(key_)), problem(std::move(problem_)) {}
  std::string key;      // the dotted key at fault ("elements.flatness"), or "" for TOML syntax
  std::string problem;  // what is wrong with it, without the place
};

// Throws CaseError with a one-line "file:line: key: what is wrong" message.
Case load_case(const std::string& path);
// The same from text; `path` names it in messages.
Case parse_case(const std::string& text, const std::string& path);

// Every input that decides a case's specimen, as text: cases with equal
// keys prepare bit-identical specimens (ovaldem paper and the sweep's
// points share one).
std::string preparation_key(const Case& c);

// A key as the parser reads it: what it must be, its default and its range,
// in the parser's own terms (run/case_keys.hpp adds units and descriptions).
// Empty `type`: a key the parser accepts but reads only when it is given.
struct CaseKeyRead {
  std::string key;  // dotted ("shear.strain_rate"); a section is its name
  std::string type, fallback, range;
};
// Parses `text` as parse_case does and appends every key the parser accepts
// or reads to `log`, once each, in the order of the parser's calls.
Case parse_case_logging(const std::string& text, const std::string& path, std::vector<CaseKeyRead>& log);

// "5.9 kPa" -> 5900. Throws std::invalid_argument naming the text.
double parse_stress(const std::string& text);

}  // namespace ovaldem::run
