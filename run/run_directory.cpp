// SPDX-License-Identifier: MIT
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

namespace ovaldem::run {

namespace fs = std::filesystem;

namespace {

// The shear step count of a state file, or -1 when it holds no shear or
// cannot be read.
long shear_step_of(const fs::path& path) {
  try {
    const solver::SavedState s = solver::load_state(path.string());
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
  write_json_file(
      (dir / "wall_time.json").string(),
      {{"prepare_s", rounded(w.prepare_s, 10)}, {"shear_s", rounded(w.shear_s, 10)}, {"segments", w.segments}});
}

void write_density_search(const fs::path& dir, const solver::DensitySearch& d) {
  Json trials = Json::array();
  for (const solver::DensitySearch::Trial& t : d.trials) trials.push_back({t.friction_deg, t.void_ratio});
  write_json_file((dir / "density.json").string(),
                  {{"e_min", d.e_min}, {"e_max", d.e_max}, {"e_target", d.e_target}, {"trials", trials}});
}

std::optional<solver::DensitySearch> read_density_search(const fs::path& dir) {
  if (!fs::exists(dir / "density.json")) return std::nullopt;
  const Json j = read_json_file((dir / "density.json").string());
  solver::DensitySearch d;
  d.e_min = number_or(j, "e_min", 0.0);
  d.e_max = number_or(j, "e_max", 0.0);
  d.e_target = number_or(j, "e_target", 0.0);
  if (const auto trials = j.find("trials"); trials != j.end() && trials->is_array())
    for (const Json& t : *trials)
      if (t.is_array() && t.size() == 2 && t[0].is_number() && t[1].is_number())
        d.trials.push_back({t[0].get<double>(), t[1].get<double>()});
  return d;
}

void write_preparation_stages(const fs::path& dir, const std::vector<solver::PreparationStage>& stages) {
  Json list = Json::array();
  for (const solver::PreparationStage& s : stages)
    list.push_back({{"stage", s.name},
                    {"steps", s.steps},
                    {"time_s", rounded(s.time, 10)},
                    {"wall_s", rounded(s.wall, 4)},
                    {"ended_by", s.ended_by},
                    {"rebuilds", s.rebuilds},
                    {"free_flight_share", rounded(s.free_flight, 10)}});
  write_json_file((dir / "preparation.json").string(), {{"stages", list}});
}

std::vector<solver::PreparationStage> read_preparation_stages(const fs::path& dir) {
  std::vector<solver::PreparationStage> stages;
  if (!fs::exists(dir / "preparation.json")) return stages;
  const Json j = read_json_file((dir / "preparation.json").string());
  if (const auto list = j.find("stages"); list != j.end() && list->is_array())
    for (const Json& s : *list)
      if (s.is_object())
        stages.push_back({s.value("stage", std::string()), s.value("steps", 0L), number_or(s, "time_s", 0.0),
                          number_or(s, "wall_s", 0.0), s.value("ended_by", std::string()), s.value("rebuilds", -1L),
                          number_or(s, "free_flight_share", -1.0)});
  return stages;
}

void save_specimen(const fs::path& dir, const solver::Specimen& specimen) {
  if (specimen.density_search) write_density_search(dir, *specimen.density_search);
  write_preparation_stages(dir, specimen.stages);
  solver::save_state((dir / "specimen.state").string(), specimen.world);
}

ResumePoint resume_point(const fs::path& dir) {
  if (fs::exists(dir / "summary.json") && fs::exists(dir / "final.state")) return {RunStage::kComplete, ""};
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
      states = solver::state_files((dir / "states").string());
    } catch (const std::runtime_error&) {  // none yet
    }
  // The newest readable snapshot: from the last name back.
  for (auto it = states.rbegin(); it != states.rend() && !consider(*it); ++it) {
  }
  if (newest_step >= 0) return {RunStage::kShearing, newest.string()};
  if (fs::exists(dir / "specimen.state")) return {RunStage::kPrepared, (dir / "specimen.state").string()};
  return {RunStage::kFresh, ""};
}

namespace {

// A run's outputs by name, beside states/*.bin: what Overwrite removes.
constexpr const char* kRunOutputs[] = {"summary.json",     "final.state",     "series.csv",
                                       "checkpoint.state", "series.csv.part", "specimen.state",
                                       "wall_time.json",   "density.json",    "preparation.json"};

std::vector<fs::path> saved_states(const fs::path& dir) {
  std::vector<fs::path> bins;
  std::error_code ec;
  if (fs::is_directory(dir / "states", ec))
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "states", ec))
      if (e.path().extension() == ".bin") bins.push_back(e.path());
  return bins;
}

std::string taken_message(const fs::path& dir, const std::string& held) {
  return dir.string() + " holds " + held + ": --resume goes on from it, --overwrite replaces it";
}

}  // namespace

RunDirectoryTaken::RunDirectoryTaken(const fs::path& dir_, const std::string& held_)
    : std::runtime_error(taken_message(dir_, held_)), dir(dir_), held(held_) {}

std::string run_held(const fs::path& dir) {
  const ResumePoint at = resume_point(dir);
  if (at.stage == RunStage::kComplete) return "a complete run (summary.json)";
  if (at.stage == RunStage::kShearing) {
    const solver::SavedState s = solver::load_state(at.state);
    char gamma[32];
    std::snprintf(gamma, sizeof gamma, "%.4f", s.world.top().x / s.shear->height);
    return std::string("a run interrupted at gamma ") + gamma + " (" + fs::relative(at.state, dir).string() + ")";
  }
  if (at.stage == RunStage::kPrepared) return "a prepared specimen (specimen.state)";
  for (const char* name : kRunOutputs)
    if (fs::exists(dir / name)) return std::string("a run's outputs (") + name + ")";
  const std::vector<fs::path> bins = saved_states(dir);
  return bins.empty() ? "" : "a run's outputs (states/" + bins.front().filename().string() + ")";
}

std::string claim_run_directory(const fs::path& dir, const std::string& case_text, Existing existing) {
  make_directory(dir);
  const fs::path copy = dir / "case.toml";
  const std::string held = existing == Existing::kResume ? "" : run_held(dir);  // a resume reads it later
  if (existing == Existing::kResume && fs::exists(copy) && solver::read_text_file(copy) != case_text)
    throw std::runtime_error(dir.string() +
                             " holds a run of another case (its case.toml differs): "
                             "resume with that case, or give another --out");
  if (existing == Existing::kRefuse && !held.empty()) throw RunDirectoryTaken(dir, held);
  if (existing == Existing::kOverwrite) {
    std::error_code ec;
    for (const char* name : kRunOutputs) fs::remove(dir / name, ec);
    for (const fs::path& bin : saved_states(dir)) fs::remove(bin, ec);
  }
  if (existing != Existing::kResume || !fs::exists(copy)) solver::write_text_file(copy, case_text);
  return held;
}

}  // namespace ovaldem::run
