// SPDX-License-Identifier: MIT
#include "run/point_status.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "run/json_file.hpp"
#include "run/run_directory.hpp"
#include "run/series_csv.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

std::string first_line(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string host_name() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

const char* state_name(PointStatus::State s) {
  switch (s) {
    case PointStatus::State::kPending:
      return "pending";
    case PointStatus::State::kRunning:
      return "running";
    case PointStatus::State::kDone:
      return "done";
    case PointStatus::State::kFailed:
      return "failed";
  }
  return "?";
}

namespace {

// The shear strain of the last whole row of a run's series.csv.part (the
// rows are written as the shear goes); NaN before the first.
double reached_gamma(const fs::path& dir) {
  std::ifstream in(dir / "series.csv.part", std::ios::binary | std::ios::ate);
  if (!in) return std::nan("");
  const std::streamoff size = in.tellg(), tail = std::min<std::streamoff>(size, 8192);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  const std::size_t end = text.rfind('\n');
  if (end == std::string::npos || end == 0) return std::nan("");
  const std::size_t start = text.rfind('\n', end - 1);
  if (start == std::string::npos) return std::nan("");  // the header alone
  const std::string& header = series_header(false);     // (gamma's column is the same in both)
  const std::size_t column = static_cast<std::size_t>(
      std::count(header.begin(), header.begin() + static_cast<long>(header.find(",gamma,") + 1), ','));
  std::istringstream row(text.substr(start + 1, end - start - 1));
  std::string field;
  for (std::size_t k = 0; k <= column && std::getline(row, field, ','); ++k) {
  }
  char* stop = nullptr;
  const double gamma = std::strtod(field.c_str(), &stop);
  return stop != field.c_str() ? gamma : std::nan("");
}

}  // namespace

PointStatus point_status(const fs::path& dir) {
  PointStatus s;
  if (fs::exists(dir / "summary.json") && fs::exists(dir / "final.state")) {
    s.state = PointStatus::State::kDone;
    try {
      const Json j = read_json_file((dir / "summary.json").string());
      s.wall_s = number_or(j, "prepare_wall_s", 0.0) + number_or(j, "shear_wall_s", 0.0);
    } catch (const std::runtime_error&) {
    }
    return s;
  }
  if (fs::exists(dir / "running")) {
    // "host pid [slurm task]": a local process that is gone left its run behind.
    std::istringstream in(first_line(dir / "running"));
    std::string host;
    long pid = 0;
    in >> host >> pid;
    const bool gone = host == host_name() && pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    if (!gone) {
      s.state = PointStatus::State::kRunning;
      s.where = first_line(dir / "running");
      s.gamma = reached_gamma(dir);
      return s;
    }
  }
  if (fs::exists(dir / "error.txt")) {
    s.state = PointStatus::State::kFailed;
    s.error = first_line(dir / "error.txt");
    return s;
  }
  s.partial = fs::exists(dir / "specimen.state");
  return s;
}

void place_points(const Study& study, const fs::path& out) {
  for (const StudyPoint& p : study.points) {
    const fs::path copy = out / p.name / "case.toml";
    if (fs::exists(copy) && solver::read_text_file(copy) != p.case_text)
      throw std::runtime_error((out / p.name).string() + " holds a run of another case than the study's point " +
                               p.name + " (was " + study.path + " edited?): remove it, or give another --out");
  }
  for (const StudyPoint& p : study.points) {
    fs::create_directories(out / p.name);
    if (!fs::exists(out / p.name / "case.toml")) solver::write_text_file(out / p.name / "case.toml", p.case_text);
  }
}

Json study_manifest(const Study& study, const fs::path& out) {
  Json points = Json::array();
  Json counts = {{"done", 0}, {"running", 0}, {"failed", 0}, {"pending", 0}};
  for (const StudyPoint& p : study.points) {
    const PointStatus s = point_status(out / p.name);
    counts[state_name(s.state)] = counts[state_name(s.state)].get<int>() + 1;
    Json parameters = Json::object();
    for (const auto& [key, value] : p.parameters) parameters[key] = value;
    Json point = {
        {"name", p.name}, {"dir", (out / p.name).string()}, {"parameters", parameters}, {"state", state_name(s.state)}};
    if (s.partial) point["resumable"] = true;
    if (!s.error.empty()) point["error"] = s.error;
    if (!s.where.empty()) point["where"] = s.where;
    if (s.state == PointStatus::State::kDone) point["wall_s"] = s.wall_s;
    points.push_back(point);
  }
  Json manifest = {{"study", study.name},
                   {"file", study.path},
                   {"study_file", fs::absolute(study.path).string()},
                   {"base", study.base}};
  add_provenance(manifest);
  manifest["counts"] = counts;
  manifest["points"] = points;
  return manifest;
}

void write_manifest(const Study& study, const fs::path& out) {
  const Json manifest = study_manifest(study, out);
  fs::create_directories(out);
  write_json_file((out / "manifest.json").string(), manifest);
}

}  // namespace ovaldem::run
