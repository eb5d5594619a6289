#include "apps/run_directory.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "apps/json.hpp"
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
    std::fprintf(stderr, "ovaldem: note: passing over %s: %s\n", path.string().c_str(), e.what());
    return -1;
  }
}

}  // namespace

std::string read_text_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text_file(const fs::path& path, const std::string& text) {
  // The pid in the temporary name: points of a study may write the same file.
  write_file_atomically(path.string(), text, path.string() + "." + std::to_string(getpid()) + ".part");
}

WallTime read_wall_time(const fs::path& dir) {
  WallTime w;
  std::ifstream in(dir / "wall_time.json");
  std::string key;
  // {"prepare_s": x, "shear_s": y, "segments": n}, as written below.
  while (in >> key) {
    if (key == "\"prepare_s\":") in >> w.prepare_s;
    else if (key == "\"shear_s\":") in >> w.shear_s;
    else if (key == "\"segments\":") in >> w.segments;
  }
  return w;
}

void write_wall_time(const fs::path& dir, const WallTime& w) {
  std::ostringstream text;
  text.precision(10);
  text << "{ \"prepare_s\": " << w.prepare_s << " , \"shear_s\": " << w.shear_s << " , \"segments\": "
       << w.segments << " }\n";
  write_text_file(dir / "wall_time.json", text.str());
}

void write_density_search(const fs::path& dir, const DensitySearch& d) {
  std::ostringstream j;
  j.precision(17);
  j << "{\"e_min\": " << d.e_min << ", \"e_max\": " << d.e_max << ", \"e_target\": " << d.e_target
    << ", \"trials\": [";
  for (std::size_t k = 0; k < d.trials.size(); ++k)
    j << (k ? ", " : "") << "[" << d.trials[k].friction_deg << ", " << d.trials[k].void_ratio << "]";
  j << "]}\n";
  write_text_file(dir / "density.json", j.str());
}

std::optional<DensitySearch> read_density_search(const fs::path& dir) {
  if (!fs::exists(dir / "density.json")) return std::nullopt;
  const Json j = read_json((dir / "density.json").string());
  DensitySearch d;
  d.e_min = j.number_or("e_min", 0.0);
  d.e_max = j.number_or("e_max", 0.0);
  d.e_target = j.number_or("e_target", 0.0);
  if (const Json* trials = j.find("trials"))
    for (const Json& t : trials->array)
      if (t.array.size() == 2) d.trials.push_back({t.array[0].number, t.array[1].number});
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
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("cannot create output directory " + dir.string() + ": " +
                             (ec ? ec.message() : std::string("a file of that name exists")));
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
