// SPDX-License-Identifier: MIT
// The study file parser (run/study_file) on arbitrary text; its base case
// is looked up beside it, as for a real study.
#include <stdexcept>

#include "run/study_file.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ovaldem::run::load_study(ovaldem::fuzz::as_file(ovaldem::fuzz::bytes(data, size), ".toml"));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
