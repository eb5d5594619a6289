// SPDX-License-Identifier: MIT
// The case file parser (run/case_file) on arbitrary text.
#include <stdexcept>
#include <string>

#include "run/case_file.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ovaldem::run::parse_case(std::string(ovaldem::fuzz::bytes(data, size)), "fuzz.toml");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
