#pragma once
// The viewer's renderer: one thread owns the GL context (OSMesa contexts are
// bound to the thread that made them) and renders what the HTTP handlers
// ask for. Frames for the page wait in a single slot: a newer one takes it
// and the older one ends as Superseded, so a fast drag never queues
// hundreds of renders. Figures (downloads) queue, a few at most.

#include <atomic>
#include <condition_variable>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "apps/view/frame_request.hpp"
#include "apps/view/frame_source.hpp"
#include "render/figure.hpp"
#include "solver/shear_zone.hpp"

namespace ovaldem::app {

struct Rendered {
  render::Image image;
  render::Metadata metadata;  // the figure's, as `ovaldem render` writes it
  std::pair<double, double> range;
  render::Window window;
  int figure_width = 0;
  bool panel = false;  // drawn (not before the shear has a curve)
  std::shared_ptr<const Snapshot> snapshot;
  // The shear zone of the frame (from the particles, bins of one mean
  // diameter, as `ovaldem band STATE`); none before the shear or while u_x
  // has no jump.
  std::optional<BandWidth> band;
  double mean_diameter = 0.0;  // [m]
};

struct Superseded : std::runtime_error {
  Superseded() : std::runtime_error("superseded by a newer frame request") {}
};
struct Busy : std::runtime_error {
  Busy() : std::runtime_error("too many figures are waiting; try again") {}
};

// The largest figure width whose frame (with the panel, if wanted) fits the
// box; 200 px when none does.
int fit_figure_width(const Snapshot& s, render::FigureOptions options, int box_width, int box_height, bool panel);

class RenderWorker {
 public:
  static constexpr std::size_t kMaxWaitingFigures = 4;

  explicit RenderWorker(FrameSource& source);
  ~RenderWorker();  // waiting requests end with an error

  // Throws Busy when the figure queue is full.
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
  std::optional<Job> frame_;
  std::deque<Job> figures_;
  bool stopping_ = false;
  std::atomic<long> renders_{0};
  std::thread thread_;
};

}  // namespace ovaldem::app
