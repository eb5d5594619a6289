// SPDX-License-Identifier: MIT
#include "solver/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ovaldem::solver {

namespace {

std::string reason(int error) { return std::strerror(error != 0 ? error : EIO); }

}  // namespace

std::string write_error(const std::string& path) { return "cannot write " + path + ": " + reason(errno); }

void require_writable_directory(const std::string& dir, const std::string& what) {
  auto refuse = [&](const std::string& why) {
    throw std::runtime_error("cannot write to the " + what + " directory " + dir + ": " + why);
  };
  std::error_code ec;
  std::filesystem::create_directories(dir.empty() ? "." : dir, ec);
  if (ec) refuse(ec.message());
  const std::string probe = (std::filesystem::path(dir.empty() ? "." : dir) / ".ovaldem-write-test").string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) refuse(reason(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void write_file_atomically(const std::string& path, std::string_view bytes, const std::string& temp_name) {
  const std::string temp = temp_name.empty() ? path + ".part" : temp_name;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + reason(errno));
  std::size_t done = 0;
  int error = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {  // 0: nothing written and no reason given; a full device
      error = n < 0 ? errno : ENOSPC;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(temp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + reason(error));
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  write_file_atomically(path, text, path + "." + std::to_string(getpid()) + ".part");
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return out + "\"";
}

}  // namespace ovaldem::solver
