// SPDX-License-Identifier: MIT
#pragma once
// What the viewer shows: a sequence of snapshots, either saved states read
// from a directory or a case running live on its own thread. The viewer
// only asks for frames by index; the client never names a file.

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/band_history.hpp"
#include "render/plot.hpp"
#include "render/stress_panel.hpp"
#include "run/case_file.hpp"
#include "run/run_directory.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::view {

// Snapshots shared by the thread that adds them and the viewer's threads.
class FrameList {
 public:
  std::size_t size() const;
  // Throws std::out_of_range for an index at or past size().
  std::shared_ptr<const solver::Snapshot> at(std::size_t index) const;
  // gamma [%] and tau [kPa] of the frames [0, end) that have a shear reference.
  render::Series stress_history(std::size_t end) const;
  // The band's widths and centre of the frames [0, end) that have one.
  render::BandHistory band_history(std::size_t end) const;
  // Measures the frame's band (render::snapshot_band) once, here.
  void push(std::shared_ptr<const solver::Snapshot> s);
  // Keeps every second frame (the first, the third, ...).
  void thin();

 private:
  struct Frame {
    std::shared_ptr<const solver::Snapshot> snapshot;
    std::optional<analysis::BandWidth> band;
    double mean_diameter;
  };
  mutable std::mutex mutex_;
  std::vector<Frame> frames_;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::string title() const = 0;
  virtual bool live() const = 0;
  virtual std::size_t count() const = 0;
  // Throws std::out_of_range for an index at or past count().
  virtual std::shared_ptr<const solver::Snapshot> frame(std::size_t index) = 0;
  // gamma [%] and tau [kPa] of the sheared frames up to `index` (the
  // stress-strain panel's curve); empty before the shear starts.
  virtual render::Series stress_history(std::size_t index) const = 0;
  // The band's evolution up to `index` (the band panel's curves).
  virtual render::BandHistory band_history(std::size_t index) const = 0;
  // The frame at `index` over a strain window (analysis/strain_window.hpp),
  // its start among the frames before it; before the shear, the frame with
  // an empty window (nothing has moved over it).
  std::shared_ptr<const solver::Snapshot> windowed(std::size_t index, double window);
  // The same for all frames.
  render::Series stress_history() const { return count() ? stress_history(count() - 1) : render::Series{}; }
  // Fixed axes for the panel, so that the curve stays put while scrubbing:
  // round axes over all frames there are.
  virtual render::StressPanelAxes panel_axes() const { return render::stress_panel_axes(stress_history()); }
  // The band panel's: the strain axis of the stress panel, widths from zero
  // to room above the largest there is.
  render::BandPanelAxes band_axes() const;
};

// Saved states (sorted by name, as `ovaldem movie` takes them). Every file
// is read at the start, so a bad one is reported before serving, and the
// snapshots are kept (about 100 kB per 1000 elements). The directory is
// followed: state files that appear later (a run still writing them; they
// are complete when they have their name) are added within a second.
class StateDirectory : public FrameSource {
 public:
  explicit StateDirectory(const std::string& dir);
  ~StateDirectory() override;
  std::string title() const override { return title_; }
  bool live() const override { return false; }
  std::size_t count() const override { return frames_.size(); }
  std::shared_ptr<const solver::Snapshot> frame(std::size_t index) override { return frames_.at(index); }
  render::Series stress_history(std::size_t index) const override { return frames_.stress_history(index + 1); }
  render::BandHistory band_history(std::size_t index) const override { return frames_.band_history(index + 1); }

 private:
  // Loads the files that sort after the last one read; the first time,
  // errors throw, later they are reported once and the file is skipped.
  void load_new(bool first);
  void follow();

  std::string dir_, title_, last_;
  FrameList frames_;
  std::mutex mutex_;
  std::condition_variable stop_;
  bool stopping_ = false;
  std::thread follower_;
};

// A case run on a thread of its own (its usual outputs go to `out_dir`),
// with a frame every 5000 steps of the preparation and every 0.2% strain of
// the shear. The run never waits for a viewer, only for pause().
class LiveRun : public FrameSource {
 public:
  enum class State { kRunning, kPaused, kDone, kFailed, kStopped };
  struct Status {
    State state;
    std::string stage, message;  // message: the error of a failed run
    double fraction;             // of the stage (preparation: of its time limit)
    std::size_t frames;
    long generation;  // grows when old frames are thinned out
  };

  // Frames kept at most; beyond, every second one is dropped (oldest first
  // in time order, so the history stays evenly spaced).
  static constexpr std::size_t kMaxFrames = 1500;

  // `existing`: what the run does with an out_dir that holds a run (run/run_directory.hpp).
  LiveRun(run::Case c, std::string out_dir, run::Existing existing, bool start_paused);
  ~LiveRun() override;  // stops the run and waits for its thread
  std::string title() const override { return case_.name; }
  bool live() const override { return true; }
  std::size_t count() const override { return frames_.size(); }
  std::shared_ptr<const solver::Snapshot> frame(std::size_t index) override { return frames_.at(index); }
  render::Series stress_history(std::size_t index) const override { return frames_.stress_history(index + 1); }
  render::BandHistory band_history(std::size_t index) const override { return frames_.band_history(index + 1); }
  // The strain axis covers the whole strain history the case will run.
  render::StressPanelAxes panel_axes() const override;

  void pause();
  void resume();
  Status status() const;

 private:
  void run();
  void publish(std::shared_ptr<const solver::Snapshot> s);
  void checkpoint(const char* stage, double fraction);  // blocks while paused

  run::Case case_;
  std::string out_dir_;
  run::Existing existing_;
  FrameList frames_;
  mutable std::mutex mutex_;         // the state below; taken before frames_'s
  std::condition_variable changed_;  // wakes a paused run
  State state_;
  bool stopping_ = false;
  std::string stage_ = "starting", message_;
  double fraction_ = 0.0;
  long generation_ = 0;
  std::thread thread_;
};

const char* to_string(LiveRun::State s);

// A title as a file-name stem the viewer can make files of (letters,
// digits and '-'; anything else becomes '_').
std::string file_stem(const std::string& title);

}  // namespace ovaldem::view
