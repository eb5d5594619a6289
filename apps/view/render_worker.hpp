// SPDX-License-Identifier: MIT
#pragma once
// The viewer's renderer: one thread owns the GL context (OSMesa contexts are
// bound to the thread that made them) and renders what the HTTP handlers
// ask for, oldest first.
//
// Frames are coalesced per client (FrameRequest::client: the page's id, or
// its connection): a client has at most one waiting frame, and its newer
// request takes that frame's place in the queue while the older one ends as
// Superseded, so a fast drag never queues hundreds of renders. (One slot
// shared by all clients let each page supersede the others: 20 pages asking
// at once got 77 frames of 500, and 5 of them none.) Clients take turns: the
// queue keeps the order in which their waiting frames came, so each gets
// every n-th render while n ask. Every waiting frame holds an HTTP thread,
// so at most kMaxWaitingClients clients wait, and a few figures (downloads,
// in the same queue); beyond, Busy.
//
// The PNG is encoded here too, so that all the CPU a render costs is this
// thread's (and llvmpipe's, which it starts): beside a live run they go at
// nice 19 (lower_thread_priority), taking only what the solver leaves.

#include <atomic>
#include <condition_variable>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

#include "analysis/shear_zone.hpp"
#include "apps/view/frame_request.hpp"
#include "apps/view/frame_source.hpp"
#include "render/figure.hpp"

namespace ovaldem::view {

struct Rendered {
  std::string png;            // frames at zlib level 1 (fast), figures at 6 with their dpi
  int width = 0, height = 0;  // [px]
  render::Metadata metadata;  // the figure's, as `ovaldem render` writes it
  std::pair<double, double> range;
  render::Window window;
  int figure_width = 0;
  bool panel = false;       // drawn (not before the shear has a curve)
  bool band_panel = false;  // drawn (not before the band has a point)
  std::shared_ptr<const solver::Snapshot> snapshot;
  // The shear zone of the frame (snapshot_band: from the particles, bins of
  // one mean diameter, as `ovaldem band STATE`).
  std::optional<analysis::BandWidth> band;
  double mean_diameter = 0.0;  // [m]
};

struct Superseded : std::runtime_error {
  Superseded() : std::runtime_error("superseded by a newer frame request") {}
};
struct Busy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Sets the calling thread, and the threads it starts after, to nice 19
// (Linux: setpriority of a thread id is that thread's), so that renders and
// movies beside a live run never slow its solver much; best effort.
void lower_thread_priority();

// The largest figure width whose frame (with `panels` side panels) fits the
// box; 200 px when none does.
int fit_figure_width(const solver::Snapshot& s, render::FigureOptions options, int box_width, int box_height,
                     int panels);

class RenderWorker {
 public:
  static constexpr std::size_t kMaxWaitingFigures = 4;
  static constexpr std::size_t kMaxWaitingClients = 64;

  explicit RenderWorker(FrameSource& source);
  ~RenderWorker();  // waiting requests end with an error

  // A frame supersedes the waiting frame of the same request.client (which
  // must not be empty). Throws Busy for a frame of a new client when
  // kMaxWaitingClients wait, and for a figure when kMaxWaitingFigures do.
  std::future<Rendered> submit(const FrameRequest& request);
  long renders() const { return renders_; }

 private:
  struct Job {
    FrameRequest request;
    std::promise<Rendered> promise;
  };
  void work();
  Rendered render(const FrameRequest& request, const render::EllipseRenderer& renderer);

  FrameSource& source_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::list<Job> queue_;                                                      // oldest first
  std::unordered_map<std::string, std::list<Job>::iterator> waiting_frames_;  // by client
  std::size_t waiting_figures_ = 0;
  bool stopping_ = false;
  std::atomic<long> renders_{0};
  std::thread thread_;
};

}  // namespace ovaldem::view
