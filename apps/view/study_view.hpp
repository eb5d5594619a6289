// SPDX-License-Identifier: MIT
#pragma once
// What the viewer serves of a study (`ovaldem view out/STUDY`): its points'
// states and table, read from the study's folder as `ovaldem sweep
// --status` reads them (run/point_status.hpp: no second source of truth),
// so that a study running here or on a cluster is followed live; its
// figures, drawn by `ovaldem plot`'s code (run/sweep_plot.hpp); each
// point's frames, opened when first asked for; and the actions a user takes
// on a study, each an `ovaldem` process of its own (the same commands a
// terminal would run), whose outcome is kept for the page.

#include <chrono>
#include <filesystem>
#include <ios>
#include <list>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <sys/types.h>

#include "apps/view/frame_view.hpp"
#include "run/json_file.hpp"
#include "run/study_file.hpp"
#include "run/sweep_plot.hpp"

namespace ovaldem::view {

// An action that does not apply now (retry a point that has not failed, a
// second run while one goes): the viewer's 409.
struct Refused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StudyView {
 public:
  // Points whose frames are held at once (their states in memory, a
  // renderer each); the one looked at longest ago is let go beyond.
  static constexpr std::size_t kOpenPoints = 4;
  // Actions remembered for the page (the newest).
  static constexpr std::size_t kActionsKept = 20;

  // `out`: the study's folder (its points are out/<point>/).
  StudyView(run::Study study, std::filesystem::path out);
  // Waits for no action: their processes go on (each point keeps its own
  // markers, so a later look finds them running or done).
  ~StudyView();

  const run::Study& study() const { return study_; }
  const std::filesystem::path& out() const { return out_; }

  // GET /api/study: the study, each point (parameters, state, its error,
  // where it runs and the strain reached, wall time, its sweep.csv values,
  // whether it has frames and movies), the table's columns, the actions.
  run::Json json() const;
  // The point's frames (its states/ folder, followed as it grows). Throws
  // std::out_of_range naming the point when the study has none of that
  // name or it has no states yet.
  std::shared_ptr<FrameView> point(const std::string& name);
  // The movie FILE made of the point (in out/<point>/movies/): its path;
  // throws std::out_of_range when there is none of that name.
  std::filesystem::path movie(const std::string& point, const std::string& file) const;
  // The figure of the table as it is now. Throws std::runtime_error (no
  // such column, nothing done yet) and std::invalid_argument (a size).
  run::SweepPlot plot(const run::SweepPlotOptions& options) const;

  // Runs a failed point again (`ovaldem point DIR`). Throws Refused when
  // it is not failed, or is being retried already.
  run::Json retry(const std::string& point);
  // The points not done: run here (`ovaldem sweep STUDY --out OUT`), or
  // submitted again to Slurm (`--slurm`, with the options of the first
  // submission) when the study was submitted there. Throws Refused while
  // such a run is going, or when nothing is pending.
  run::Json run_pending();

 private:
  struct Action {
    std::string what, point, log;  // point: "" for the whole study
    std::streamoff log_start = 0;  // the log's size when the action began
    pid_t pid = 0;
    std::string state = "running";  // running, done, failed
    int exit_status = 0;
    std::string message;  // the log's last line when it ended
    std::chrono::system_clock::time_point started;
  };
  run::Json start(std::vector<std::string> args, const std::string& what, const std::string& point,
                  const std::filesystem::path& log);
  void reap();  // the actions' processes, as they end
  bool submitted_to_slurm() const;

  const run::Study study_;
  const std::filesystem::path out_;
  mutable std::mutex mutex_;                                            // what follows
  std::list<std::pair<std::string, std::shared_ptr<FrameView>>> open_;  // most recently used first
  std::vector<Action> actions_;
  bool stopping_ = false;
  std::thread reaper_;
};

// Whether a viewer's input is a study: a study's folder (it holds the
// manifest.json `ovaldem sweep` writes) or a study file (it has [axes]).
bool is_study(const std::string& input);
// The study of such an input; `out` its folder, "" for the input folder or
// the study's default. Throws std::runtime_error naming the folder or file
// when the study file is gone or malformed.
std::unique_ptr<StudyView> open_study(const std::string& input, const std::string& out);

}  // namespace ovaldem::view
