// SPDX-License-Identifier: MIT
#pragma once
// What the fuzz targets share: the libFuzzer entry point, and a way to hand
// the readers that take a path their input as a file (in /dev/shm when it
// exists: a write there costs microseconds).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace ovaldem::fuzz {

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The input written to a file of this process named with `suffix`.
inline std::string as_file(std::string_view input, const char* suffix) {
  static const std::string dir = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/ovaldem-fuzz-" + std::to_string(getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(input.data(), static_cast<std::streamsize>(input.size()));
  return path;
}

}  // namespace ovaldem::fuzz
