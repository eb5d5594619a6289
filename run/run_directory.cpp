#include "run/run_directory.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "run/json_file.hpp"
#include "run/progress.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::app {

namespace fs = std::filesystem;

namespace {

// The shear step count of a state file, or -1 when it holds no shear or
// cannot be read.
long shear_step_of(const fs::path& path) {
  try {
    const SavedState s = load_state(path.string());
    return s.shear ? s.world.step_count() : -1;
  } catch (const std::exception& e) {
    note("passing over %s: %s", path.string().c_str(), e.what());
    return -1;
  }
}

}  // namespace

void make_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("cannot create output directory " + dir.string() + ": " +
                             (ec ? ec.message() : std::string("a file of that name exists")));
}

WallTime read_wall_time(const fs::path& dir) {
  WallTime w;
  if (!fs::exists(dir / "wall_time.json")) return w;
  const Json j = read_json_file((dir / "wall_time.json").string());
  w.prepare_s = number_or(j, "prepare_s", 0.0);
  w.shear_s = number_or(j, "shear_s", 0.0);
  w.segments = static_cast<int>(number_or(j, "segments", 0.0));
  return w;
}

void write_wall_time(const fs::path& dir, const WallTime& w) {
  write_json_file((dir / "wall_time.json").string(),
                  {{"prepare_s", rounded(w.prepare_s, 10)}, {"shear_s", rounded(w.shear_s, 10)}, {"segments", w.segments}});
}

void write_density_search(const fs::path& dir, const DensitySearch& d) {
  Json trials = Json::array();
  for (const DensitySearch::Trial& t : d.trials) trials.push_back({t.friction_deg, t.void_ratio});
  write_json_file((dir / "density.json").string(),
                  {{"e_min", d.e_min}, {"e_max", d.e_max}, {"e_target", d.e_target}, {"trials", trials}});
}

std::optional<DensitySearch> read_density_search(const fs::path& dir) {
  if (!fs::exists(dir / "density.json")) return std::nullopt;
  const Json j = read_json_file((dir / "density.json").string());
  DensitySearch d;
  d.e_min = number_or(j, "e_min", 0.0);
  d.e_max = number_or(j, "e_max", 0.0);
  d.e_target = number_or(j, "e_target", 0.0);
  if (const auto trials = j.find("trials"); trials != j.end() && trials->is_array())
    for (const Json& t : *trials)
      if (t.is_array() && t.size() == 2 && t[0].is_number() && t[1].is_number())
        d.trials.push_back({t[0].get<double>(), t[1].get<double>()});
  return d;
}

ResumePoint resume_point(const fs::path& dir) {
  using Stage = ResumePoint::Stage;
  if (fs::exists(dir / "summary.json") && fs::exists(dir / "final.state")) return {Stage::Complete, ""};
  fs::path newest;
  long newest_step = -1;
  auto consider = [&](const fs::path& p) {
    const long step = fs::exists(p) ? shear_step_of(p) : -1;
    if (step > newest_step) {
      newest_step = step;
      newest = p;
    }
    return step >= 0;
  };
  consider(dir / "checkpoint.state");
  std::vector<std::string> states;
  if (fs::is_directory(dir / "states")) try {
      states = state_files((dir / "states").string());
    } catch (const std::runtime_error&) {  // none yet
    }
  // The newest readable snapshot: from the last name back.
  for (auto it = states.rbegin(); it != states.rend() && !consider(*it); ++it) {
  }
  if (newest_step >= 0) return {Stage::Shearing, newest.string()};
  if (fs::exists(dir / "specimen.state")) return {Stage::Prepared, (dir / "specimen.state").string()};
  return {Stage::Fresh, ""};
}

void claim_run_directory(const fs::path& dir, const std::string& case_text, bool resume) {
  make_directory(dir);
  std::error_code ec;
  const fs::path copy = dir / "case.toml";
  if (resume && fs::exists(copy)) {
    if (read_text_file(copy) != case_text)
      throw std::runtime_error(dir.string() + " holds a run of another case (its case.toml differs): "
                               "resume with that case, or give another --out");
    return;
  }
  if (!resume) {
    for (const char* name : {"checkpoint.state", "series.csv.part", "series.csv", "final.state", "summary.json",
                             "specimen.state", "wall_time.json", "density.json"})
      fs::remove(dir / name, ec);
    if (fs::is_directory(dir / "states"))
      for (const fs::directory_entry& e : fs::directory_iterator(dir / "states", ec))
        if (e.path().extension() == ".bin") fs::remove(e.path(), ec);
  }
  write_text_file(copy, case_text);
}

}  // namespace ovaldem::app
