// SPDX-License-Identifier: MIT
#pragma once
// A test's own scratch folder, emptied when made and removed at the end.
// ctest runs a file's test cases as parallel processes, so the name holds
// the process id.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace ovaldem::test {

class TempDir {
 public:
  explicit TempDir(const std::string& stem)
      : path_(std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;  // a destructor may not throw; a folder left in /tmp is harmless
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace ovaldem::test
