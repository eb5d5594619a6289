// SPDX-License-Identifier: MIT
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
//   GET  /api/seek?gamma=G  the index of the frame nearest a shear strain
//   POST /api/run, /api/pause   the live run
//   POST /api/movie?...     make a movie of all frames with one view
//   GET  /api/movie         the movie job's status
//   GET  /api/movie/file    the finished movie
//
// A study (apps/view/study_view.hpp) is served as a page of its own at /,
// and each of its points as the page above under /point/NAME/ (every route
// above with that prefix), made when first asked for:
//
//   GET  /api/study         the study, its points' states and its table (JSON)
//   GET  /api/study/plot?...    a figure of the table, as `ovaldem plot sweep.csv`
//                           (PNG; X-Plot-Dots: where each point's dot is)
//   POST /api/study/retry?point=NAME   run a failed point again
//   POST /api/study/run     run the pending points here (`ovaldem sweep`), or
//                           submit them to Slurm when the study went there
//   GET  /point/NAME/movies/FILE   a movie made of the point
//
// Malformed requests get 400 with {"error": reason}; a missing frame 404; a
// request that does not apply (pause a saved run, a second movie) 409; a
// superseded frame 409; too much waiting 503. On loopback, a request
// addressed to another host, or a POST from another origin, gets 403.
//
// With a token (required beyond loopback, as Jupyter does it) every request
// without it gets 401: it comes as the cookie ovaldem_token_PORT (HttpOnly,
// SameSite=Strict, so no other site's page sends it), as the header
// `Authorization: token T` (scripts), or as `?token=T` on the page, which
// answers with that cookie. The server never prints the token.
//
// No thread waits on a client: a connection reaches one of the HTTP
// threads only once its request header is in, and goes back to reception
// between requests (apps/view/guarded_server.hpp: the deadlines for a
// header and for sending an answer, the per-address limit off loopback).
// Threads are started as requests find none idle, up to kMaxHttpThreads,
// and end after a few idle seconds, so that waiting frames (at most
// RenderWorker::kMaxWaitingClients) cannot keep /api/status waiting, and a
// burst leaves no threads behind.

#include <atomic>
#include <memory>
#include <string>

#include "apps/view/frame_view.hpp"

namespace httplib {
struct Request;
struct Response;
}  // namespace httplib

namespace ovaldem::view {

class GuardedServer;
class StudyView;

class ViewServer {
 public:
  static constexpr int kMaxEventStreams = 4;
  static constexpr int kMaxHttpThreads = 128;

  // `live` is the source when it is a live run (else null); movies go to
  // `out_dir`. A token (is_valid_token) is required of every request; empty:
  // none, which only a loopback address may be served with.
  ViewServer(FrameSource& source, LiveRun* live, std::string out_dir, std::string token = {});
  // A study's page and its points.
  explicit ViewServer(StudyView& study, std::string token = {});
  ~ViewServer();

  // Binds (port 0: any free one) and returns the port; throws
  // std::runtime_error naming host and port when it cannot, and
  // std::invalid_argument beyond loopback without a token.
  int bind(const std::string& host, int port);
  // Serves until stop() (from another thread or a signal handler's thread).
  void serve();
  void stop();
  long renders() const { return single_ ? single_->renderer.renders() : 0; }
  int event_streams() const { return streams_; }

 private:
  ViewServer(std::shared_ptr<FrameView> single, StudyView* study, std::string token);
  void routes();
  void guard_routes();
  void info_routes();
  void image_routes();
  void control_routes();
  void study_routes();
  // Whether the request shows the token (or none is needed); sets the
  // cookie on the answer to a right `?token=` on the page.
  bool authorized(const httplib::Request& req, httplib::Response& res) const;
  // What a request's path names: the one run, or the point of /point/NAME/.
  // Throws std::out_of_range (a 404) when it names none.
  std::shared_ptr<FrameView> view_of(const httplib::Request& req) const;

  std::shared_ptr<FrameView> single_;  // the one run (null for a study)
  StudyView* study_ = nullptr;
  std::unique_ptr<GuardedServer> http_;
  std::atomic<int> streams_{0};
  std::atomic<bool> stopping_{false};
  bool loopback_ = true;  // bound to a loopback address
  int listener_ = -1;     // the listening socket
  const std::string token_;
  std::string cookie_;  // its name: one per port, so that two viewers on a host keep theirs
};

}  // namespace ovaldem::view
