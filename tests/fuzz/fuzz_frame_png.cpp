// SPDX-License-Identifier: MIT
// A frame read back for its shear zone, as `ovaldem band FRAME.png` does it:
// the PNG reader, the calibration from its metadata and the colormap's
// inversion, on arbitrary bytes.
#include <stdexcept>

#include "run/band_measurement.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ovaldem::run::BandOptions o;
  o.input = ovaldem::fuzz::as_file(ovaldem::fuzz::bytes(data, size), ".png");
  try {
    ovaldem::run::measure_band_of(o);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
