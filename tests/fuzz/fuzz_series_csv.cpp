// SPDX-License-Identifier: MIT
// The series CSV readers: `ovaldem plot`'s, and the prefix a resumed run
// continues (run/series_csv), on arbitrary bytes.
#include <stdexcept>

#include "run/series_csv.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ovaldem::fuzz::as_file(ovaldem::fuzz::bytes(data, size), ".csv");
  try {
    ovaldem::run::read_series_csv(path);
  } catch (const std::runtime_error&) {
  }
  try {
    ovaldem::run::read_series_prefix(path, 1000, false);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
