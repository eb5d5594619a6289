// SPDX-License-Identifier: MIT
#include "apps/view/movie_job.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "analysis/strain_window.hpp"
#include "apps/view/render_worker.hpp"
#include "render/movie_sink.hpp"

namespace ovaldem::view {

const char* to_string(MovieJob::State s) {
  switch (s) {
    case MovieJob::State::kIdle:
      return "idle";
    case MovieJob::State::kRunning:
      return "running";
    case MovieJob::State::kDone:
      return "done";
    case MovieJob::State::kFailed:
      return "failed";
  }
  return "unknown";
}

MovieJob::MovieJob(FrameSource& source, std::string out_dir) : source_(source), out_dir_(std::move(out_dir)) {}

MovieJob::~MovieJob() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

bool MovieJob::start(const FrameRequest& request) {
  std::lock_guard lock(mutex_);
  if (status_.state == State::kRunning) return false;
  if (thread_.joinable()) thread_.join();  // the last job, finished
  // A name of our own making: the client never names a path.
  const std::string name = file_stem(source_.title()) + "-movie-" + std::to_string(++made_) + ".mp4";
  status_ = {State::kRunning, 0, 0, name, ""};
  path_.clear();
  thread_ = std::thread([this, request, p = (std::filesystem::path(out_dir_) / name).string()] { run(request, p); });
  return true;
}

MovieJob::Status MovieJob::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::string MovieJob::path() const {
  std::lock_guard lock(mutex_);
  return path_;
}

void MovieJob::run(FrameRequest q, std::string path) {
  if (source_.live()) lower_thread_priority();  // and x264's threads, started after
  try {
    std::filesystem::create_directories(out_dir_);
    // One phase, in frames of one size: the shear's frames once there are
    // any (the top plate holds still), else the preparation's, up to the
    // highest point any of them reaches (falling grains, a descending plate).
    std::vector<std::shared_ptr<const solver::Snapshot>> all, sheared;
    for (std::size_t i = 0, n = source_.count(); i < n; ++i) {
      all.push_back(source_.frame(i));
      if (all.back()->has_reference) sheared.push_back(all.back());
    }
    if (q.view.panel && sheared.empty())
      throw std::runtime_error("the stress-strain panel needs the shear, which has not started");
    if (render::info(q.view.figure.quantity).window && sheared.empty())
      throw std::runtime_error(std::string("a movie of ") + render::info(q.view.figure.quantity).key +
                               " needs the shear, which has not started");
    const std::vector<std::shared_ptr<const solver::Snapshot>>& frames = sheared.empty() ? all : sheared;
    if (sheared.empty()) {
      double top = 0.0;
      for (const auto& s : frames) top = std::max(top, render::default_top(*s));
      q.view.figure.top = top;
    }
    {
      std::lock_guard lock(mutex_);
      status_.total = static_cast<long>(frames.size());
    }
    render::MovieOptions m;
    m.movie = path;
    m.figure = q.view.figure;
    m.video.fps = q.fps;
    m.stress_panel = q.view.panel;
    m.panel = source_.panel_axes();
    m.band_panel = q.view.band;
    m.band_axes = source_.band_axes();
    if (!m.figure.range)  // one range for the whole movie: the last frame's, as `ovaldem movie`
      m.figure.range = render::automatic_range(*frames.back(), m.figure.quantity, m.figure.colormap);
    render::MovieSink sink(m);
    // An incremental field: each frame over the window before it.
    std::optional<analysis::WindowHistory> window;
    if (render::info(m.figure.quantity).window) window.emplace(q.view.window);
    for (const auto& s : frames) {
      if (stopping_) return;
      if (window && s->has_reference)
        sink.consume(window->next(*s, "step " + std::to_string(s->step)));
      else if (!window)
        sink.consume(*s);
      std::lock_guard lock(mutex_);
      ++status_.done;
    }
    sink.close();
    std::lock_guard lock(mutex_);
    status_.state = State::kDone;
    path_ = path;
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    status_.state = State::kFailed;
    status_.error = e.what();
  }
}

}  // namespace ovaldem::view
