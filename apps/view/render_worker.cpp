// SPDX-License-Identifier: MIT
#include "apps/view/render_worker.hpp"

#include <algorithm>
#include <cassert>

#include <sys/resource.h>
#include <unistd.h>

#include "render/band_history.hpp"
#include "render/compose_frame.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"

namespace ovaldem::view {

void lower_thread_priority() { ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 19); }

int fit_figure_width(const solver::Snapshot& s, render::FigureOptions o, int box_width, int box_height, int panels) {
  const auto fits = [&](int w) {
    o.width = w;
    try {
      const auto [fw, fh] = render::figure_size(s, o);
      return fh <= box_height && fw + panels * render::side_panel_width(fh) <= box_width;
    } catch (const std::invalid_argument&) {
      return false;
    }
  };
  int lo = 200, hi = std::max(200, std::min(box_width, render::EllipseRenderer::kMaxSize));
  if (!fits(lo)) return lo;
  while (lo < hi) {  // the height grows with the width
    const int mid = lo + (hi - lo + 1) / 2;
    if (fits(mid))
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

RenderWorker::RenderWorker(FrameSource& source) : source_(source) {
  thread_ = std::thread([this] { work(); });
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::future<Rendered> RenderWorker::submit(const FrameRequest& request) {
  Job job{request, {}};
  std::future<Rendered> result = job.promise.get_future();
  std::lock_guard lock(mutex_);
  if (stopping_) throw std::runtime_error("the viewer is stopping");
  if (request.kind == FrameRequest::Kind::kFrame) {
    assert(!request.client.empty());
    if (const auto waiting = waiting_frames_.find(request.client); waiting != waiting_frames_.end()) {
      // In the old one's place: asking again does not lose the client its turn.
      waiting->second->promise.set_exception(std::make_exception_ptr(Superseded()));
      *waiting->second = std::move(job);
      return result;
    }
    if (waiting_frames_.size() >= kMaxWaitingClients) throw Busy("too many clients are waiting for frames; try again");
    queue_.push_back(std::move(job));
    waiting_frames_.emplace(request.client, std::prev(queue_.end()));
  } else {
    if (waiting_figures_ >= kMaxWaitingFigures) throw Busy("too many figures are waiting; try again");
    queue_.push_back(std::move(job));
    ++waiting_figures_;
  }
  wake_.notify_one();
  return result;
}

void RenderWorker::work() {
  if (source_.live()) lower_thread_priority();  // before the GL context starts llvmpipe's threads
  std::unique_ptr<render::GlContext> gl;
  std::unique_ptr<render::EllipseRenderer> renderer;
  std::exception_ptr gl_error;
  try {
    gl = std::make_unique<render::GlContext>();
    renderer = std::make_unique<render::EllipseRenderer>(*gl);
  } catch (...) {
    gl_error = std::current_exception();  // every request gets it
  }
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) break;
      job = std::move(queue_.front());
      queue_.pop_front();
      if (job.request.kind == FrameRequest::Kind::kFrame)
        waiting_frames_.erase(job.request.client);
      else
        --waiting_figures_;
    }
    try {
      if (gl_error) std::rethrow_exception(gl_error);
      Rendered done = render(job.request, *renderer);
      ++renders_;  // first: whoever has the frame finds it counted
      job.promise.set_value(std::move(done));
    } catch (...) {
      job.promise.set_exception(std::current_exception());
    }
  }
  std::lock_guard lock(mutex_);
  const auto stopped = std::make_exception_ptr(std::runtime_error("the viewer is stopping"));
  for (Job& j : queue_) j.promise.set_exception(stopped);
}

Rendered RenderWorker::render(const FrameRequest& q, const render::EllipseRenderer& renderer) {
  Rendered out;
  out.snapshot =
      render::info(q.view.figure.quantity).window ? source_.windowed(q.index, q.view.window) : source_.frame(q.index);
  const solver::Snapshot& s = *out.snapshot;
  render::FigureOptions o = q.view.figure;
  const render::Series history = q.view.panel ? source_.stress_history(q.index) : render::Series{};
  const render::BandHistory bands = q.view.band ? source_.band_history(q.index) : render::BandHistory{};
  out.panel = q.view.panel && !history.x.empty();
  out.band_panel = q.view.band && !bands.empty();
  if (q.kind == FrameRequest::Kind::kFrame)
    o.width = fit_figure_width(s, o, q.box_width, q.box_height, int{q.view.panel} + int{q.view.band});
  render::Figure fig = render::render_figure(renderer, s, o);
  const bool room = fig.image.height >= render::kMinSidePanelHeight;  // else no room for a plot
  out.panel = out.panel && room;
  out.band_panel = out.band_panel && room;
  // Axes over every frame there is, so the curves stay put while scrubbing.
  fig.image = render::compose_frame(
      fig.image, o.width,
      {out.panel ? &history : nullptr, source_.panel_axes(), out.band_panel ? &bands : nullptr, source_.band_axes()});
  const bool figure = q.kind == FrameRequest::Kind::kFigure;
  out.png = render::encode_png(fig.image, fig.metadata, figure ? o.dpi : 96, figure ? 6 : 1);
  out.width = fig.image.width;
  out.height = fig.image.height;
  out.metadata = std::move(fig.metadata);
  out.range = fig.range;
  out.window = fig.window;
  out.figure_width = o.width;
  out.mean_diameter = analysis::mean_diameter(s);
  out.band = analysis::snapshot_band(s);
  return out;
}

}  // namespace ovaldem::view
