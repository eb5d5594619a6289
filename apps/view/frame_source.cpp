// SPDX-License-Identifier: MIT
#include "apps/view/frame_source.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "analysis/strain_window.hpp"
#include "render/ticks.hpp"
#include "run/run_case.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::view {

namespace {

std::out_of_range no_frame(std::size_t index, std::size_t count) {
  return std::out_of_range("frame " + std::to_string(index) + " does not exist (there are " + std::to_string(count) +
                           ")");
}

// Thrown from the watcher to end a run the viewer is leaving.
struct Stopped {};

}  // namespace

std::size_t FrameList::size() const {
  std::lock_guard lock(mutex_);
  return frames_.size();
}

std::shared_ptr<const solver::Snapshot> FrameList::at(std::size_t index) const {
  std::lock_guard lock(mutex_);
  if (index >= frames_.size()) throw no_frame(index, frames_.size());
  return frames_[index].snapshot;
}

render::Series FrameList::stress_history(std::size_t end) const {
  std::lock_guard lock(mutex_);
  render::Series s;
  for (std::size_t i = 0; i < end && i < frames_.size(); ++i)
    if (frames_[i].snapshot->has_reference) {
      s.x.push_back(100.0 * frames_[i].snapshot->gamma);
      s.y.push_back(frames_[i].snapshot->tau / 1e3);
    }
  return s;
}

render::BandHistory FrameList::band_history(std::size_t end) const {
  std::lock_guard lock(mutex_);
  render::BandHistory h;
  for (std::size_t i = 0; i < end && i < frames_.size(); ++i)
    if (const Frame& f = frames_[i]; f.band)
      h.add(100.0 * f.snapshot->gamma, *f.band, f.snapshot->y_bottom, f.mean_diameter);
  return h;
}

void FrameList::push(std::shared_ptr<const solver::Snapshot> s) {
  Frame f{s, analysis::snapshot_band(*s), analysis::mean_diameter(*s)};  // outside the lock: a few milliseconds
  std::lock_guard lock(mutex_);
  frames_.push_back(std::move(f));
}

void FrameList::thin() {
  std::lock_guard lock(mutex_);
  std::vector<Frame> kept;
  for (std::size_t i = 0; i < frames_.size(); i += 2) kept.push_back(frames_[i]);
  frames_ = std::move(kept);
}

StateDirectory::StateDirectory(const std::string& dir) : dir_(dir) {
  namespace fs = std::filesystem;
  // out/CASE/states is titled CASE.
  fs::path path = fs::absolute(dir).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  title_ = (path.filename() == "states" ? path.parent_path() : path).filename().string();
  load_new(true);
  follower_ = std::thread([this] { follow(); });
}

StateDirectory::~StateDirectory() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  stop_.notify_all();
  follower_.join();
}

void StateDirectory::load_new(bool first) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  try {
    files = solver::state_files(dir_);
  } catch (const std::runtime_error&) {
    if (first) throw;
    return;  // gone for a moment: keep what we have
  }
  for (const std::string& file : files) {
    if (!last_.empty() && file <= last_) continue;
    last_ = file;  // tried once, good or bad
    try {
      const solver::SavedState st = solver::load_state(file);
      // Titled like `ovaldem render` titles a state: by its file's stem.
      frames_.push(std::make_shared<const solver::Snapshot>(
          solver::make_snapshot(st.world, st.shear ? &*st.shear : nullptr, fs::path(file).stem().string())));
    } catch (const std::runtime_error& e) {
      if (first) throw;
      std::fprintf(stderr, "ovaldem view: skipping %s\n", e.what());
    }
  }
}

void StateDirectory::follow() {
  std::unique_lock lock(mutex_);
  while (!stop_.wait_for(lock, std::chrono::seconds(1), [&] { return stopping_; })) {
    lock.unlock();
    load_new(false);
    lock.lock();
  }
}

std::string file_stem(const std::string& title) {
  std::string stem;
  for (char ch : title) stem += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
  return stem.empty() ? "ovaldem" : stem;
}

const char* to_string(LiveRun::State s) {
  switch (s) {
    case LiveRun::State::kRunning:
      return "running";
    case LiveRun::State::kPaused:
      return "paused";
    case LiveRun::State::kDone:
      return "done";
    case LiveRun::State::kFailed:
      return "failed";
    case LiveRun::State::kStopped:
      return "stopped";
  }
  return "unknown";
}

LiveRun::LiveRun(run::Case c, std::string out_dir, run::Existing existing, bool start_paused)
    : case_(std::move(c)),
      out_dir_(std::move(out_dir)),
      existing_(existing),
      state_(start_paused ? State::kPaused : State::kRunning) {
  thread_ = std::thread([this] { run(); });
}

LiveRun::~LiveRun() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::shared_ptr<const solver::Snapshot> FrameSource::windowed(std::size_t index, double window) {
  const std::shared_ptr<const solver::Snapshot> now = frame(index);
  const std::string name = "frame " + std::to_string(index);
  if (!now->has_reference) {
    auto still = std::make_shared<solver::Snapshot>(*now);
    still->window = solver::StrainWindow{window, now->step, now->gamma, 0.0, name, name};
    return still;
  }
  std::vector<double> gammas;
  std::vector<std::size_t> sheared;
  for (std::size_t i = 0; i < index; ++i)
    if (const std::shared_ptr<const solver::Snapshot> f = frame(i); f->has_reference) {
      gammas.push_back(f->gamma);
      sheared.push_back(i);
    }
  const std::optional<std::size_t> k = analysis::choose_window_start(gammas, now->gamma, window);
  const std::size_t start = k ? sheared[*k] : index;
  return std::make_shared<solver::Snapshot>(analysis::incremental(
      *now, analysis::window_start(*frame(start), "frame " + std::to_string(start)), window, name));
}

render::BandPanelAxes FrameSource::band_axes() const {
  const render::BandHistory all = count() ? band_history(count() - 1) : render::BandHistory{};
  return render::band_axes(panel_axes().gamma_percent, std::max(all.top(), 1.0));
}

render::StressPanelAxes LiveRun::panel_axes() const {
  render::StressPanelAxes axes = FrameSource::panel_axes();
  const auto [lo, hi] = solver::gamma_extent(case_.shear);
  axes.gamma_percent = render::nice_axis(100.0 * lo, 100.0 * hi);
  return axes;
}

void LiveRun::pause() {
  std::lock_guard lock(mutex_);
  if (state_ == State::kRunning) state_ = State::kPaused;
  changed_.notify_all();
}

void LiveRun::resume() {
  std::lock_guard lock(mutex_);
  if (state_ == State::kPaused) state_ = State::kRunning;
  changed_.notify_all();
}

LiveRun::Status LiveRun::status() const {
  std::lock_guard lock(mutex_);
  return {state_, stage_, message_, fraction_, frames_.size(), generation_};
}

void LiveRun::publish(std::shared_ptr<const solver::Snapshot> s) {
  std::lock_guard lock(mutex_);  // the count and the generation change together
  if (frames_.size() >= kMaxFrames) {
    frames_.thin();
    ++generation_;
  }
  frames_.push(std::move(s));
}

void LiveRun::checkpoint(const char* stage, double fraction) {
  std::unique_lock lock(mutex_);
  stage_ = stage;
  fraction_ = fraction;
  changed_.wait(lock, [&] { return stopping_ || state_ != State::kPaused; });
  if (stopping_) throw Stopped{};
}

void LiveRun::run() {
  run::RunWatcher watcher;
  long calls = 0;
  // The checkpoint comes first, so that nothing is published once pause()
  // has returned (the frame of a paused checkpoint follows the resume).
  watcher.prepare = [&](const solver::World& world, const char* stage, double fraction) {
    checkpoint(stage, fraction);
    if (calls++ % 5 == 0)
      publish(std::make_shared<const solver::Snapshot>(solver::make_snapshot(world, nullptr, case_.name)));
  };
  watcher.shear_every = std::max(1L, std::lround(0.002 / (case_.shear.strain_rate * case_.world.dt)));
  watcher.shear = [&](const solver::World& world, const solver::ShearTest& test) {
    checkpoint("shear", test.progress());
    publish(std::make_shared<const solver::Snapshot>(solver::make_snapshot(world, &test.state(), case_.name)));
  };
  State end = State::kDone;
  std::string message;
  try {
    checkpoint("starting", 0.0);
    run::run_case_result(case_, out_dir_, run::MovieRequest{}, watcher, existing_);
  } catch (const Stopped&) {
    end = State::kStopped;
  } catch (const std::exception& e) {
    end = State::kFailed;
    message = e.what();
  }
  std::lock_guard lock(mutex_);
  state_ = end;
  message_ = message;
  if (end == State::kDone) fraction_ = 1.0;
}

}  // namespace ovaldem::view
