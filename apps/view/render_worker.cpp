#include "apps/view/render_worker.hpp"

#include <algorithm>

#include "render/gl_context.hpp"
#include "render/stress_panel.hpp"

namespace ovaldem::app {

int fit_figure_width(const Snapshot& s, render::FigureOptions o, int box_width, int box_height, bool panel) {
  const auto fits = [&](int w) {
    o.width = w;
    try {
      const auto [fw, fh] = render::figure_size(s, o);
      return fh <= box_height && fw + (panel ? render::stress_panel_width(fh) : 0) <= box_width;
    } catch (const std::invalid_argument&) {
      return false;
    }
  };
  int lo = 200, hi = std::max(200, std::min(box_width, render::EllipseRenderer::kMaxSize));
  if (!fits(lo)) return lo;
  while (lo < hi) {  // the height grows with the width
    const int mid = lo + (hi - lo + 1) / 2;
    if (fits(mid)) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

RenderWorker::RenderWorker(FrameSource& source) : source_(source) { thread_ = std::thread([this] { work(); }); }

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
  if (request.kind == FrameRequest::Kind::Frame) {
    if (frame_) frame_->promise.set_exception(std::make_exception_ptr(Superseded()));
    frame_ = std::move(job);
  } else {
    if (figures_.size() >= kMaxWaitingFigures) throw Busy();
    figures_.push_back(std::move(job));
  }
  wake_.notify_one();
  return result;
}

void RenderWorker::work() {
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
      wake_.wait(lock, [&] { return stopping_ || frame_ || !figures_.empty(); });
      if (stopping_) break;
      if (frame_) {  // the page's frame first: it is what someone is looking at
        job = std::move(*frame_);
        frame_.reset();
      } else {
        job = std::move(figures_.front());
        figures_.pop_front();
      }
    }
    try {
      if (gl_error) std::rethrow_exception(gl_error);
      job.promise.set_value(render(job.request, *renderer));
      ++renders_;
    } catch (...) {
      job.promise.set_exception(std::current_exception());
    }
  }
  std::lock_guard lock(mutex_);
  const auto stopped = std::make_exception_ptr(std::runtime_error("the viewer is stopping"));
  if (frame_) frame_->promise.set_exception(stopped);
  for (Job& j : figures_) j.promise.set_exception(stopped);
}

Rendered RenderWorker::render(const FrameRequest& q, const render::EllipseRenderer& renderer) {
  Rendered out;
  out.snapshot = source_.frame(q.index);
  const Snapshot& s = *out.snapshot;
  render::FigureOptions o = q.view.figure;
  const render::Series history = q.view.panel ? source_.stress_history(q.index) : render::Series{};
  out.panel = q.view.panel && !history.x.empty();
  if (q.kind == FrameRequest::Kind::Frame) o.width = fit_figure_width(s, o, q.box_width, q.box_height, q.view.panel);
  render::Figure fig = render::render_figure(renderer, s, o);
  out.panel = out.panel && fig.image.height >= render::kMinStressPanelHeight;  // else no room for a plot
  if (out.panel) {
    // Axes over every frame there is, so the curve stays put while scrubbing.
    const render::StressPanelAxes axes = source_.panel_axes();
    fig.image = render::with_stress_panel(fig.image, o.width, history, axes);
  }
  out.image = std::move(fig.image);
  out.metadata = std::move(fig.metadata);
  out.range = fig.range;
  out.window = render::figure_window(s, o);
  out.figure_width = o.width;
  out.mean_diameter = mean_diameter(s);
  if (s.has_reference) {
    try {
      out.band = measure_band(displacement_profile(s, out.mean_diameter));
    } catch (const std::invalid_argument&) {
      // no band to measure yet
    }
  }
  return out;
}

}  // namespace ovaldem::app
