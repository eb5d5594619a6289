// SPDX-License-Identifier: MIT
#include "run/shared_specimen.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <chrono>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

#include "run/case_file.hpp"
#include "run/interrupt.hpp"
#include "run/point_status.hpp"
#include "run/run_case.hpp"
#include "run/run_directory.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

namespace {

// FNV-1a, 64 bits, as 16 hex digits: a file name for a preparation key.
std::string key_name(const std::string& key) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

bool process_gone(const std::string& marker) {
  std::istringstream in(marker);
  std::string host;
  long pid = 0;
  in >> host >> pid;
  return host == host_name() && pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

void copy_specimen(const fs::path& from, const fs::path& to) {
  for (const char* record : {"density.json", "preparation.json"})
    if (fs::exists(from / record)) fs::copy_file(from / record, to / record, fs::copy_options::overwrite_existing);
  const fs::path temp = to / ("specimen.state." + std::to_string(getpid()) + ".part");
  fs::copy_file(from / "specimen.state", temp, fs::copy_options::overwrite_existing);
  fs::rename(temp, to / "specimen.state");
}

// The point's specimen from the study's shared ones, prepared here if no
// other point has it or is making it.
void obtain_specimen(const Case& c, const fs::path& dir) {
  const fs::path shared = shared_specimen_dir(dir.parent_path(), c);
  fs::create_directories(shared);
  const fs::path lock = shared / "lock";
  const std::string me = host_name() + " " + std::to_string(getpid());
  for (bool said = false;; said = true) {
    if (fs::exists(shared / "specimen.state")) {
      copy_specimen(shared, dir);
      std::printf("  specimen: shared with the study's other points that prepare alike (%s)\n",
                  shared.string().c_str());
      return;
    }
    const int fd = open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string line = me + "\n";
      if (write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
        close(fd);
        fs::remove(lock);
        throw std::runtime_error("cannot write " + lock.string());
      }
      close(fd);
      try {
        double seconds = 0.0;
        const solver::Specimen s = prepare_case(c, seconds);
        save_specimen(shared, s);
        copy_specimen(shared, dir);
        write_wall_time(dir, WallTime{seconds, 0.0, 0});
      } catch (...) {
        fs::remove(lock);
        throw;
      }
      fs::remove(lock);
      return;
    }
    // Another point prepares it; a local one that died left its lock.
    if (process_gone(first_line(lock))) {
      std::error_code ec;
      fs::remove(lock, ec);
      continue;
    }
    if (!said) std::printf("  specimen: waiting for %s (%s)\n", shared.string().c_str(), first_line(lock).c_str());
    std::fflush(stdout);
    if (const int signal = stop_signal())
      throw Interrupted(signal_name(signal) + " while waiting for the shared specimen");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

}  // namespace

fs::path shared_specimen_dir(const fs::path& out, const Case& c) {
  return out / "specimens" / key_name(preparation_key(c));
}

void run_point(const fs::path& dir, int threads) {
  const fs::path case_path = dir / "case.toml";
  if (!fs::exists(case_path))
    throw std::runtime_error(dir.string() + ": no case.toml (not a point of a study placed by ovaldem sweep)");
  std::string where = host_name() + " " + std::to_string(getpid());
  if (const char* job = std::getenv("SLURM_ARRAY_JOB_ID"))
    where += std::string(" slurm ") + job + "_" +
             (std::getenv("SLURM_ARRAY_TASK_ID") ? std::getenv("SLURM_ARRAY_TASK_ID") : "");
  solver::write_text_file(dir / "running", where + "\n");
  std::error_code ec;
  fs::remove(dir / "error.txt", ec);
  try {
    Case c = load_case(case_path.string());
    c.threads = threads;
    if (resume_point(dir).stage == RunStage::kFresh) obtain_specimen(c, dir);
    run_case_result(c, dir.string(), MovieRequest{}, RunWatcher{}, Existing::kResume);
  } catch (const Interrupted&) {
    fs::remove(dir / "running", ec);
    throw;
  } catch (const std::exception& e) {
    solver::write_text_file(dir / "error.txt", std::string(e.what()) + "\n");
    fs::remove(dir / "running", ec);
    throw;
  }
  fs::remove(dir / "running", ec);
}

}  // namespace ovaldem::run
