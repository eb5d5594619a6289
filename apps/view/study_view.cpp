// SPDX-License-Identifier: MIT
#include "apps/view/study_view.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include <sys/wait.h>

#include "run/child_process.hpp"
#include "run/point_status.hpp"
#include "run/series_csv.hpp"
#include "run/shared_specimen.hpp"
#include "run/sweep_table.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::view {

namespace fs = std::filesystem;

namespace {

bool has_states(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  try {
    return !solver::state_files(dir.string()).empty();
  } catch (const std::runtime_error&) {  // none there yet
    return false;
  }
}

// The movies made of a point (out/<point>/movies/*.mp4), by name.
std::vector<std::string> movies_of(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "movies", ec))
    if (e.path().extension() == ".mp4" && e.is_regular_file()) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

// What an action's log says of its outcome: its last error line
// ("ovaldem: error: ..."), else its last line that says something; of what
// was written from byte `from` on (a point's log holds its earlier runs too).
std::string outcome_line(const fs::path& log, std::streamoff from) {
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg(), tail = std::min<std::streamoff>(size - std::min(from, size), 4096);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  std::string line, error;
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l, '\n');) {
    if (const auto cr = l.rfind('\r'); cr != std::string::npos) l = l.substr(cr + 1);  // a progress bar's last state
    if (l.find_first_not_of(" \t") != std::string::npos) line = l;
    if (l.rfind("ovaldem: error: ", 0) == 0) error = l;
  }
  return error.empty() ? line : error;
}

run::Json number_or_null(double v) { return std::isfinite(v) ? run::Json(v) : run::Json(nullptr); }

}  // namespace

StudyView::StudyView(run::Study study, fs::path out) : study_(std::move(study)), out_(std::move(out)) {
  reaper_ = std::thread([this] { reap(); });
}

StudyView::~StudyView() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  reaper_.join();
}

bool StudyView::submitted_to_slurm() const { return fs::exists(out_ / "slurm" / "jobs.txt"); }

run::Json StudyView::json() const {
  const std::string table_name = (out_ / "sweep.csv").string();
  const run::TextTable table = run::parse_csv_text(run::sweep_csv_text(study_, out_), table_name);
  const std::size_t state_column = table.index("state", table_name), error_column = table.index("error", table_name);
  run::Json columns = run::Json::array(), labels = run::Json::object();
  for (std::size_t c = state_column + 1; c < error_column; ++c) columns.push_back(table.columns[c]);
  run::Json shown = run::Json::array();  // the table's columns on the page: sweep.md's
  for (const run::SweepColumn& c : run::sweep_columns()) {
    if (*c.label) labels[c.key] = c.label;
    if (c.in_markdown && std::find(columns.begin(), columns.end(), c.key) != columns.end()) shown.push_back(c.key);
  }
  std::map<std::string, int> counts = {{"pending", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  run::Json points = run::Json::array();
  for (std::size_t k = 0; k < study_.points.size(); ++k) {
    const run::StudyPoint& p = study_.points[k];
    const fs::path dir = out_ / p.name;
    const run::PointStatus s = run::point_status(dir);
    ++counts[run::state_name(s.state)];
    run::Json parameters = run::Json::object(), values = run::Json::object();
    for (const auto& [key, value] : p.parameters) parameters[key] = value;
    const std::vector<std::string>& row = table.rows.at(k);
    for (std::size_t c = state_column + 1; c < error_column; ++c) {
      char* end = nullptr;
      const double v = std::strtod(row[c].c_str(), &end);
      if (!row[c].empty() && end && *end == '\0') values[table.columns[c]] = v;
    }
    run::Json point = {{"name", p.name},
                       {"parameters", parameters},
                       {"state", run::state_name(s.state)},
                       {"error", s.error},
                       {"where", s.where},
                       {"resumable", s.partial},
                       {"gamma", number_or_null(s.gamma)},
                       {"wall_s", s.state == run::PointStatus::State::kDone ? run::Json(s.wall_s) : run::Json(nullptr)},
                       {"values", values},
                       {"frames", has_states(dir / "states")},
                       {"movies", movies_of(dir)}};
    points.push_back(point);
  }
  run::Json j = {{"study", study_.name},         {"description", study_.description},
                 {"file", study_.path},          {"base", study_.base},
                 {"out", out_.string()},         {"axes", study_.axes},
                 {"slurm", submitted_to_slurm()}};
  run::add_provenance(j);
  j["counts"] = counts;
  j["columns"] = columns;
  j["shown"] = shown;
  j["labels"] = labels;
  j["points"] = points;
  run::Json actions = run::Json::array();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Action& a : actions_)
    actions.push_back({{"what", a.what},
                       {"point", a.point},
                       {"state", a.state},
                       {"exit_status", a.exit_status},
                       {"message", a.message},
                       {"log", a.log},
                       {"started", std::chrono::duration<double>(a.started.time_since_epoch()).count()}});
  j["actions"] = actions;
  return j;
}

std::shared_ptr<FrameView> StudyView::point(const std::string& name) {
  if (!study_.find(name)) throw std::out_of_range("study " + study_.name + " has no point '" + name + "'");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = open_.begin(); it != open_.end(); ++it)
      if (it->first == name) {
        open_.splice(open_.begin(), open_, it);
        return open_.front().second;
      }
  }
  const fs::path dir = out_ / name;
  if (!has_states(dir / "states"))
    throw std::out_of_range("point " + name + " has no states yet (" + (dir / "states").string() + ")");
  // Read outside the lock: a point's states take a while, the table none.
  auto view = std::make_shared<FrameView>(std::make_unique<StateDirectory>((dir / "states").string()),
                                          (dir / "movies").string());
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [open_name, open_view] : open_)
    if (open_name == name) return open_view;  // another request opened it meanwhile
  open_.emplace_front(name, view);
  // Beyond the bound, the point looked at longest ago goes, unless it is
  // making a movie (its requests in flight keep their own reference).
  for (auto it = open_.end(); open_.size() > kOpenPoints && it != open_.begin();) {
    --it;
    if (it->second->movie.status().state != MovieJob::State::kRunning) it = open_.erase(it);
  }
  return view;
}

fs::path StudyView::movie(const std::string& point, const std::string& file) const {
  if (!study_.find(point)) throw std::out_of_range("study " + study_.name + " has no point '" + point + "'");
  const std::vector<std::string> files = movies_of(out_ / point);
  if (std::find(files.begin(), files.end(), file) == files.end())
    throw std::out_of_range("point " + point + " has no movie '" + file + "'");
  return out_ / point / "movies" / file;
}

run::SweepPlot StudyView::plot(const run::SweepPlotOptions& options) const {
  const std::string name = (out_ / "sweep.csv").string();
  return run::draw_sweep_plot(run::parse_csv_text(run::sweep_csv_text(study_, out_), name), name, options);
}

run::Json StudyView::start(std::vector<std::string> args, const std::string& what, const std::string& point,
                           const fs::path& log) {
  // The caller holds the lock.
  fs::create_directories(log.parent_path());
  std::ofstream(log, std::ios::app) << "ovaldem view: " << what << "\n";
  Action a;
  std::error_code ec;
  a.log_start = static_cast<std::streamoff>(fs::file_size(log, ec));
  a.what = what;
  a.point = point;
  a.log = log.string();
  a.started = std::chrono::system_clock::now();
  a.pid = run::spawn_logged(args, log);
  actions_.push_back(a);
  if (actions_.size() > kActionsKept) {
    const auto ended =
        std::find_if(actions_.begin(), actions_.end(), [](const Action& x) { return x.state != "running"; });
    if (ended != actions_.end()) actions_.erase(ended);
  }
  return {{"what", what}, {"point", point}, {"state", "running"}, {"log", a.log}};
}

run::Json StudyView::retry(const std::string& name) {
  const run::StudyPoint* p = study_.find(name);
  if (!p) throw std::out_of_range("study " + study_.name + " has no point '" + name + "'");
  const run::PointStatus s = run::point_status(out_ / name);
  std::lock_guard<std::mutex> lock(mutex_);
  // A run of the pending points leaves failed ones alone (`ovaldem sweep`
  // without --retry-failed), so a retry may go beside it.
  for (const Action& a : actions_)
    if (a.state == "running" && a.point == name) throw Refused("point " + name + " is being retried already");
  if (s.state != run::PointStatus::State::kFailed)
    throw Refused("point " + name + " is " + run::state_name(s.state) + ", not failed: there is nothing to retry");
  return start(
      {run::self_executable(), "point", (out_ / name).string(), "--threads", std::to_string(study_.threads_per_run)},
      "retry " + name, name, out_ / name / "log.txt");
}

run::Json StudyView::run_pending() {
  int waiting = 0;
  for (const run::StudyPoint& p : study_.points) {
    const run::PointStatus::State s = run::point_status(out_ / p.name).state;
    waiting += s == run::PointStatus::State::kPending;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Action& a : actions_)
    if (a.state == "running" && a.point.empty()) throw Refused("the study is being run already (" + a.what + ")");
  if (waiting == 0)
    throw Refused("study " + study_.name + " has no pending points (failed ones are retried one by one)");
  std::vector<std::string> args = {run::self_executable(), "sweep", fs::absolute(study_.path).string(), "--out",
                                   out_.string()};
  std::string what = "run the " + std::to_string(waiting) + " pending points here";
  if (submitted_to_slurm()) {
    args.push_back("--slurm");
    std::ifstream options(out_ / "slurm" / "options.txt");
    for (std::string line; std::getline(options, line);) args.push_back(line);
    what = "submit the " + std::to_string(waiting) + " pending points to Slurm";
  }
  return start(args, what, "", out_ / "view-actions.log");
}

void StudyView::reap() {
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) return;
      for (Action& a : actions_) {
        int status = 0;
        if (a.state != "running" || waitpid(a.pid, &status, WNOHANG) != a.pid) continue;
        a.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        a.state = a.exit_status == 0 ? "done" : "failed";
        a.message = outcome_line(a.log, a.log_start);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

bool is_study(const std::string& input) {
  return fs::is_directory(input) ? fs::exists(fs::path(input) / "manifest.json") : run::is_study_file(input);
}

std::unique_ptr<StudyView> open_study(const std::string& input, const std::string& out) {
  if (!fs::is_directory(input)) {
    run::Study study = run::load_study(input);
    const fs::path dir = out.empty() ? fs::path("out") / study.name : fs::path(out);
    return std::make_unique<StudyView>(std::move(study), dir);
  }
  const std::string manifest_path = (fs::path(input) / "manifest.json").string();
  const run::Json manifest = run::read_json_file(manifest_path);
  std::string file = manifest.value("study_file", "");
  if (file.empty() || !fs::exists(file)) file = manifest.value("file", "");
  if (file.empty() || !fs::exists(file))
    throw std::runtime_error(manifest_path + ": the study file it names (" +
                             manifest.value("file", std::string("none")) +
                             ") is not there: give it, as `ovaldem view STUDY.toml --out " + input + "`");
  return std::make_unique<StudyView>(run::load_study(file), out.empty() ? fs::path(input) : fs::path(out));
}

}  // namespace ovaldem::view
