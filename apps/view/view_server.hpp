#pragma once
// `ovaldem view`: an HTTP server over the off-screen renderer (remote
// rendering, as ParaView Web does it). The browser shows images and sends
// requests; every pixel is made here. Endpoints (all answers JSON unless
// an image or a movie):
//
//   GET  /                  the page (no external assets)
//   GET  /api/info          title, live or saved, frame count, choices, limits
//   GET  /api/status        frames, the live run's state and progress, the movie job
//   GET  /api/events        the same as server-sent events, on every change
//   GET  /api/frame?...     a frame fitted to the viewport (PNG; X-Frame-Info: JSON)
//   GET  /api/figure?...    a figure-quality PNG of a chosen width, as `ovaldem render`
//   POST /api/run, /api/pause   the live run
//   POST /api/movie?...     make a movie of all frames with one view
//   GET  /api/movie         the movie job's status
//   GET  /api/movie/file    the finished movie
//
// Malformed requests get 400 with {"error": reason}; a missing frame 404; a
// request that does not apply (pause a saved run, a second movie) 409; a
// superseded frame 409; too much waiting 503. On loopback, a request
// addressed to another host, or a POST from another origin, gets 403.

#include <atomic>
#include <memory>
#include <string>

#include "apps/view/frame_source.hpp"
#include "apps/view/movie_job.hpp"
#include "apps/view/render_worker.hpp"

namespace httplib {
class Server;
}

namespace ovaldem::app {

class ViewServer {
 public:
  static constexpr int kMaxEventStreams = 4;

  // `live` is the source when it is a live run (else null); movies go to `out_dir`.
  ViewServer(FrameSource& source, LiveRun* live, std::string out_dir);
  ~ViewServer();

  // Binds (port 0: any free one) and returns the port; throws
  // std::runtime_error naming host and port when it cannot.
  int bind(const std::string& host, int port);
  // Serves until stop() (from another thread or a signal handler's thread).
  void serve();
  void stop();
  long renders() const { return renderer_.renders(); }

 private:
  void routes();
  // The render count changes with every frame: not worth an event.
  std::string status_json(bool with_renders) const;

  FrameSource& source_;
  LiveRun* live_;
  RenderWorker renderer_;
  MovieJob movie_;
  std::unique_ptr<httplib::Server> http_;
  std::atomic<int> streams_{0};
  std::atomic<bool> stopping_{false};
  bool loopback_ = true;  // bound to a loopback address
};

}  // namespace ovaldem::app
