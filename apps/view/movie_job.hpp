// SPDX-License-Identifier: MIT
#pragma once
// "Make movie" on the viewer: every frame there is now, rendered with one
// view through the movie pipeline (render/movie_sink) on a thread of its
// own (its own GL context), into a file the viewer names itself. One job
// at a time; its progress is polled.

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "apps/view/frame_request.hpp"
#include "apps/view/frame_source.hpp"

namespace ovaldem::view {

class MovieJob {
 public:
  enum class State { kIdle, kRunning, kDone, kFailed };
  struct Status {
    State state = State::kIdle;
    long done = 0, total = 0;
    std::string file, error;  // file: the name only (in the viewer's output directory)
  };

  MovieJob(FrameSource& source, std::string out_dir);
  ~MovieJob();  // stops a running job; its partial file is left as .part

  // False when a job is running already.
  bool start(const FrameRequest& request);
  Status status() const;
  // The finished movie's path, or "" when there is none.
  std::string path() const;

 private:
  void run(FrameRequest request, std::string path);

  FrameSource& source_;
  std::string out_dir_;
  mutable std::mutex mutex_;
  Status status_;
  std::string path_;
  int made_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

const char* to_string(MovieJob::State s);

}  // namespace ovaldem::view
