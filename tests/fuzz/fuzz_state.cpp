// SPDX-License-Identifier: MIT
// The state reader (solver/state_io) on arbitrary bytes. A version-4 input
// gets its length and checksum made right first, so that the fuzzer reaches
// the parser behind them (the flips the checksum catches are tested in
// test_state_file); every other version goes in as it is.
#include <cstring>
#include <stdexcept>

#include "solver/crc32.hpp"
#include "solver/state_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string input(ovaldem::fuzz::bytes(data, size));
  if (input.size() >= 28 && input.compare(0, 8, std::string("OVALDEM\0", 8)) == 0 && input[8] == 4) {
    const std::uint64_t length = input.size();
    std::memcpy(input.data() + 16, &length, sizeof length);
    const std::uint32_t crc = ovaldem::solver::crc32(std::string_view(input).substr(0, input.size() - 4));
    std::memcpy(input.data() + input.size() - 4, &crc, sizeof crc);
  }
  try {
    ovaldem::solver::parse_state(input, "fuzz.state");
  } catch (const std::runtime_error&) {  // refused, naming the file: fine; anything else is a finding
  }
  return 0;
}
