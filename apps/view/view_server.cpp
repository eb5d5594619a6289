// SPDX-License-Identifier: MIT
#include "apps/view/view_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include "apps/view/access.hpp"
#include "apps/view/guarded_server.hpp"
#include "apps/view/page.hpp"  // generated: kViewPage, kStudyPage, kPageStyle (apps/view/page.html, ...)
#include "apps/view/study_view.hpp"
#include "render/png_io.hpp"
#include "run/json_file.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::view {

namespace {

using Kind = FrameRequest::Kind;

// Headers carry ASCII only.
std::string ascii(std::string s) {
  for (char& ch : s)
    if (static_cast<unsigned char>(ch) >= 0x80) ch = '?';
  return s;
}

void answer_error(httplib::Response& res, int status, const std::string& reason) {
  res.status = status;
  res.set_content(run::Json{{"error", reason}}.dump() + "\n", "application/json");
}

// A metadata value that is a number, or null.
run::Json metadata_number(const render::Metadata& m, const char* key) {
  try {
    return std::stod(render::metadata_value(m, key));
  } catch (const std::exception&) {
    return nullptr;
  }
}

// What the page needs of a frame beside its pixels (the X-Frame-Info header).
run::Json frame_info(const FrameRequest& q, const Rendered& r, std::size_t frames) {
  const solver::Snapshot& s = *r.snapshot;
  const render::Metadata& m = r.metadata;
  std::istringstream cell(render::metadata_value(m, "CellPixels"));
  int c[4] = {0, 0, 0, 0};
  cell >> c[0] >> c[1] >> c[2] >> c[3];
  run::Json band = nullptr;
  if (r.band) {
    const double d = r.mean_diameter;
    band = {{"fwhm_d", r.band->fwhm / d},
            {"w10_90_d", r.band->w10_90 / d},
            {"erf_d", r.band->erf / d},
            {"centre_mm", 1e3 * r.band->centre},
            {"jump_d", r.band->jump / d}};
  }
  return {{"index", q.index},
          {"frames", frames},
          {"title", s.case_name},
          {"step", s.step},
          {"time", s.time},
          {"gamma", s.gamma},
          {"sheared", s.has_reference},
          {"quantity", render::metadata_value(m, "Quantity")},
          {"label", render::metadata_value(m, "QuantityLabel")},
          {"range", {r.range.first, r.range.second}},
          {"width", r.width},
          {"height", r.height},
          {"figure_width", r.figure_width},
          {"panel", r.panel},
          {"band_panel", r.band_panel},
          {"metres_per_pixel", metadata_number(m, "MetresPerPixel")},
          {"origin", {metadata_number(m, "OriginX"), metadata_number(m, "OriginY")}},
          {"cell", {c[0], c[1], c[2], c[3]}},
          {"window_mm", {1e3 * r.window.x0, 1e3 * r.window.x1, 1e3 * r.window.y0, 1e3 * r.window.y1}},
          {"zoom", q.view.figure.zoom},
          {"mean_diameter_mm", 1e3 * r.mean_diameter},
          {"band", band}};
}

// What the server answers to, and whether the request carries options (the
// others refuse parameters rather than ignore them).
struct Endpoint {
  const char* method;
  const char* path;
  bool options;
};
constexpr Endpoint kEndpoints[] = {
    {"GET", "/", true},
    {"GET", "/page.css", false},
    {"GET", "/api/info", false},
    {"GET", "/api/status", false},
    {"GET", "/api/events", false},
    {"GET", "/api/frame", true},
    {"GET", "/api/figure", true},
    {"GET", "/api/seek", true},
    {"POST", "/api/run", false},
    {"POST", "/api/pause", false},
    {"POST", "/api/movie", true},
    {"GET", "/api/movie", false},
    {"GET", "/api/movie/file", false},
    {"GET", "/api/study", false},
    {"GET", "/api/study/plot", true},
    {"POST", "/api/study/retry", true},
    {"POST", "/api/study/run", false},
};

// A point's routes are the one run's under /point/NAME.
constexpr const char* kPointPrefix = "(?:/point/([^/]+))?";

// "/point/NAME/api/frame" -> "/api/frame"; other paths as they are.
std::string endpoint_path(const std::string& path) {
  if (path.rfind("/point/", 0) != 0) return path;
  const std::size_t slash = path.find('/', 7);
  return slash == std::string::npos ? "" : path.substr(slash);
}

// 405 for a known path with the wrong method, 400 for parameters where
// none are taken; else on to the routes (which answer 404 for the rest).
httplib::Server::HandlerResponse check_endpoint(const httplib::Request& req, httplib::Response& res) {
  const std::string method = req.method == "HEAD" ? "GET" : req.method;
  const std::string path = endpoint_path(req.path);
  const Endpoint* known = nullptr;
  for (const Endpoint& e : kEndpoints)
    if (path == e.path) {
      known = &e;
      if (method == e.method) {
        if (e.options || req.params.empty()) return httplib::Server::HandlerResponse::Unhandled;
        answer_error(res, 400, std::string(e.method) + " " + e.path + " takes no parameters");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
  if (!known) return httplib::Server::HandlerResponse::Unhandled;
  answer_error(res, 405, ascii(req.method) + " " + req.path + ": use " + known->method);
  res.set_header("Allow", known->method);
  return httplib::Server::HandlerResponse::Handled;
}

// A file's bytes as a download named `name`.
void send_file(httplib::Response& res, const std::string& path, const char* type, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) return answer_error(res, 500, "cannot read " + ascii(name));
  res.set_content(bytes.str(), type);
  res.set_header("Content-Disposition", "attachment; filename=\"" + ascii(name) + "\"");
}

// The figure a study page asks for (GET /api/study/plot): the options of
// `ovaldem plot sweep.csv`, by the same names (y: columns with commas).
run::SweepPlotOptions sweep_plot_options(const httplib::Params& params) {
  run::SweepPlotOptions o;
  o.width = 900;
  o.height = 600;
  for (const auto& param : params) {
    // Not a structured binding: clang 14 (the fuzz build's) cannot capture one in a lambda.
    const std::string &key = param.first, &value = param.second;
    const auto flag = [&] {
      if (value != "0" && value != "1") throw std::invalid_argument(key + ": give 0 or 1");
      return value == "1";
    };
    const auto size = [&] {
      std::size_t used = 0;
      const int v = std::stoi(value, &used);
      if (used != value.size()) throw std::invalid_argument(key + ": give a whole number of pixels");
      return v;
    };
    if (key == "x")
      o.x = value;
    else if (key == "y") {
      o.y.clear();
      std::istringstream in(value);
      for (std::string c; std::getline(in, c, ',');) o.y.push_back(c);
    } else if (key == "by")
      o.by = value;
    else if (key == "bars") {
      if (value != "ci95" && value != "range") throw std::invalid_argument("bars: give ci95 or range");
      o.bars = value;
    } else if (key == "swap")
      o.swap = flag();
    else if (key == "log_x")
      o.log_x = flag();
    else if (key == "runout")
      o.runout = value;
    else if (key == "levels")
      o.levels = value;
    else if (key == "width")
      o.width = size();
    else if (key == "height")
      o.height = size();
    else if (key == "title")
      o.title = value;
    else
      throw std::invalid_argument("plot: unknown option '" + ascii(key) +
                                  "' (x, y, by, bars, swap, log_x, runout, levels, width, height, title)");
  }
  if (o.x.empty() || o.y.empty()) throw std::invalid_argument("plot: give x=PARAMETER and y=COLUMN[,COLUMN...]");
  return o;
}

// A file name of our own making for a downloaded figure.
std::string figure_name(const Rendered& r, std::size_t index) {
  return file_stem(r.snapshot->case_name) + "-" + std::to_string(index) + "-" +
         render::metadata_value(r.metadata, "Quantity") + ".png";
}

}  // namespace

ViewServer::ViewServer(FrameSource& source, LiveRun* live, std::string out_dir, std::string token)
    : ViewServer(std::make_shared<FrameView>(source, live, std::move(out_dir)), nullptr, std::move(token)) {}

ViewServer::ViewServer(StudyView& study, std::string token) : ViewServer(nullptr, &study, std::move(token)) {}

ViewServer::ViewServer(std::shared_ptr<FrameView> single, StudyView* study, std::string token)
    : single_(std::move(single)),
      study_(study),
      http_(std::make_unique<GuardedServer>(kMaxHttpThreads)),
      token_(std::move(token)) {
  if (!token_.empty() && !is_valid_token(token_)) throw std::invalid_argument("the viewer's token is malformed");
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a
  // second viewer would share a busy port silently instead of failing.
  // Called for the listening socket alone (the last one tried is the one bound).
  http_->set_socket_options([this](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    listener_ = sock;
  });
  http_->set_payload_max_length(4096);  // requests carry their options in the query
  http_->set_keep_alive_timeout(2);     // an idle kept-alive connection waits in reception this long
  routes();
}

ViewServer::~ViewServer() { stop(); }

int ViewServer::bind(const std::string& host, int port) {
  loopback_ = is_loopback_host(host);
  if (!loopback_ && token_.empty()) throw std::invalid_argument("serving " + host + " beyond loopback needs a token");
  const int bound = port == 0 ? http_->bind_to_any_port(host) : http_->bind_to_port(host, port) ? port : -1;
  if (bound <= 0)
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) +
                             " (the port is in use, or that is not an address of this machine)");
  // httplib listens with a backlog of 5: connections beyond, in a burst of
  // pages, were dropped and retried by the client a second later. Listening
  // again sets the backlog (Linux).
  ::listen(listener_, kMaxHttpThreads);
  cookie_ = "ovaldem_token_" + std::to_string(bound);
  return bound;
}

void ViewServer::serve() { http_->listen_after_bind(); }

void ViewServer::stop() {
  stopping_ = true;
  http_->stop_serving();
}

bool ViewServer::authorized(const httplib::Request& req, httplib::Response& res) const {
  if (token_.empty()) return true;
  if (req.path == "/" && req.has_param("token") && same_token(req.get_param_value("token"), token_)) {
    res.set_header("Set-Cookie", cookie_ + "=" + token_ + "; Path=/; HttpOnly; SameSite=Strict");
    return true;
  }
  const std::string auth = req.get_header_value("Authorization");
  if (auth.rfind("token ", 0) == 0 && same_token(auth.substr(6), token_)) return true;
  for (std::size_t k = 0, n = req.get_header_value_count("Cookie"); k < n; ++k)
    if (same_token(cookie_value(req.get_header_value("Cookie", k), cookie_), token_)) return true;
  return false;
}

namespace {

// The status of a view (the render count changes with every frame: not
// worth an event).
std::string status_json(const FrameView& v, bool with_renders) {
  run::Json j = {{"frames", v.source.count()}};
  if (with_renders) j["renders"] = v.renderer.renders();
  if (v.live) {
    const LiveRun::Status s = v.live->status();
    j["generation"] = s.generation;
    j["run"] = {{"state", to_string(s.state)}, {"stage", s.stage}, {"fraction", s.fraction}, {"message", s.message}};
  } else {
    j["generation"] = 0;
    j["run"] = nullptr;
  }
  const MovieJob::Status m = v.movie.status();
  j["movie"] = {
      {"state", to_string(m.state)}, {"done", m.done}, {"total", m.total}, {"file", m.file}, {"error", m.error}};
  return j.dump();
}

}  // namespace

std::shared_ptr<FrameView> ViewServer::view_of(const httplib::Request& req) const {
  const std::string point = req.matches.size() > 1 ? req.matches[1].str() : "";
  if (point.empty()) {
    if (!single_) throw std::out_of_range("this viewer shows a study: a point's frames are under /point/NAME/");
    return single_;
  }
  if (!study_) throw std::out_of_range("this viewer shows one run: there are no points");
  return study_->point(point);
}

void ViewServer::routes() {
  guard_routes();
  info_routes();
  image_routes();
  control_routes();
  if (study_) study_routes();
}

// Errors as JSON, the token and loopback checks before any route, and an
// exception as a 500 naming it.
void ViewServer::guard_routes() {
  using httplib::Request;
  using httplib::Response;
  http_->set_error_handler(httplib::Server::HandlerWithResponse([](const Request& req, Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    answer_error(res, res.status,
                 res.status == 404 ? "no such endpoint: " + ascii(req.method + " " + req.path) : "malformed request");
    return httplib::Server::HandlerResponse::Handled;
  }));
  // Served on loopback, the viewer answers only requests addressed to
  // loopback (no DNS rebinding: a page of another site cannot read frames)
  // and takes POSTs only from its own pages (no cross-site Run or Pause).
  http_->set_pre_routing_handler([this](const Request& req, Response& res) {
    if (!authorized(req, res)) {
      answer_error(res, 401,
                   "this viewer needs its token: open the address it printed at start (/?token=...), "
                   "or send the header 'Authorization: token T'");
      res.set_header("WWW-Authenticate", "token");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!loopback_) return check_endpoint(req, res);
    const std::string host = req.get_header_value("Host");
    if (!is_loopback_host(host)) {
      answer_error(res, 403,
                   "Host '" + ascii(host.substr(0, 80)) +
                       "' is not this viewer: it serves loopback only "
                       "(start it with --host to serve beyond)");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.method == "POST" && req.has_header("Origin") && !is_loopback_host(req.get_header_value("Origin"))) {
      answer_error(res, 403, "cross-site request refused");
      return httplib::Server::HandlerResponse::Handled;
    }
    return check_endpoint(req, res);
  });
  http_->set_exception_handler([](const Request&, Response& res, std::exception_ptr e) {
    try {
      std::rethrow_exception(e);
    } catch (const std::out_of_range& x) {  // a point, a frame or a file that is not there
      answer_error(res, 404, x.what());
    } catch (const Refused& x) {  // an action that does not apply now
      answer_error(res, 409, x.what());
    } catch (const std::exception& x) {
      answer_error(res, 500, x.what());
    } catch (...) {
      answer_error(res, 500, "internal error");
    }
  });
}

// The page, what it shows (info, status) and the status as it changes.
void ViewServer::info_routes() {
  using httplib::Request;
  using httplib::Response;
  const std::string P = kPointPrefix;
  if (!study_)
    http_->Get("/", [](const Request&, Response& res) { res.set_content(kViewPage, "text/html; charset=utf-8"); });
  http_->Get("/page.css",
             [](const Request&, Response& res) { res.set_content(kPageStyle, "text/css; charset=utf-8"); });

  http_->Get(P + "/api/info", [this](const Request& req, Response& res) {
    const auto v = view_of(req);
    run::Json quantities = run::Json::array();
    for (const std::string& key : render::quantity_keys())
      quantities.push_back({{"key", key}, {"label", render::info(render::parse_quantity(key)).label}});
    const run::Json info = {
        {"title", v->source.title()},
        {"live", v->live != nullptr},
        {"frames", v->source.count()},
        {"quantities", quantities},
        {"colormaps", {"viridis", "coolwarm", "grey"}},
        {"limits", {{"frame_side", kMaxFrameSide}, {"movie_width", kMaxMovieWidth}, {"zoom", render::kMaxZoom}}}};
    res.set_content(info.dump(), "application/json");
  });

  http_->Get(P + "/api/status", [this](const Request& req, Response& res) {
    res.set_content(status_json(*view_of(req), true), "application/json");
  });

  http_->Get(P + "/api/events", [this](const Request& req, Response& res) {
    const auto v = view_of(req);
    if (++streams_ > kMaxEventStreams) {
      --streams_;
      answer_error(res, 503, "too many event streams are open");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    // Sends the status whenever it changes (checked five times a second),
    // and a comment every 10 s so that a vanished client is noticed. The
    // stream holds its view, so that a study's point stays open while watched.
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, v, last = std::string(), quiet = 0](std::size_t, httplib::DataSink& sink) mutable {
          for (int waited = 0; !stopping_; ++waited) {
            const std::string now = status_json(*v, false);
            if (now != last) {
              last = now;
              const std::string event = "event: status\ndata: " + now + "\n\n";
              return sink.write(event.data(), event.size());
            }
            if (++quiet % 50 == 0) return sink.write(": ping\n\n", 9);
            if (!sink.is_writable()) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
          }
          sink.done();
          return true;
        },
        [this](bool) { --streams_; });
  });

  // The frame nearest a shear strain (two points side by side at one gamma).
  http_->Get(P + "/api/seek", [this](const Request& req, Response& res) {
    const auto v = view_of(req);
    double gamma = 0.0;
    try {
      std::size_t used = 0;
      const std::string text = req.get_param_value("gamma");
      gamma = std::stod(text, &used);
      if (used != text.size() || !std::isfinite(gamma)) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      return answer_error(res, 400, "seek: give gamma=G, a number (the shear strain, 0.05 for 5%)");
    }
    const std::size_t n = v->source.count();
    if (n == 0) return answer_error(res, 404, "there are no frames yet");
    std::size_t best = 0;
    double best_gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = v->source.frame(k);
      const double gap = s->has_reference ? std::abs(s->gamma - gamma) : std::numeric_limits<double>::infinity();
      if (gap < best_gap || (k == 0 && !s->has_reference)) {
        best = k;
        best_gap = std::min(gap, best_gap);
      }
    }
    res.set_content(run::Json{{"index", best}, {"gamma", v->source.frame(best)->gamma}}.dump(), "application/json");
  });
}

// Frames for the page and figures to download.
void ViewServer::image_routes() {
  using httplib::Request;
  using httplib::Response;
  const auto serve_image = [this](const Request& req, Response& res, Kind kind) {
    const auto v = view_of(req);
    FrameRequest q;
    std::future<Rendered> pending;
    try {
      q = parse_frame_request(kind, req.params, v->source.count());
      // A client without an id is its connection (an id has no '.' or ':'),
      // not its address: the pages behind one SSH tunnel share an address.
      if (kind == Kind::kFrame && q.client.empty()) q.client = req.remote_addr + ":" + std::to_string(req.remote_port);
      pending = v->renderer.submit(q);
    } catch (const BadRequest& e) {
      return answer_error(res, 400, e.what());
    } catch (const Busy& e) {
      return answer_error(res, 503, e.what());
    }
    try {
      const Rendered r = pending.get();
      res.set_content(r.png, "image/png");
      // Headers carry ASCII only: the rest as JSON's \u escapes.
      res.set_header("X-Frame-Info", frame_info(q, r, v->source.count()).dump(-1, ' ', /*ensure_ascii=*/true));
      res.set_header("Cache-Control", "no-store");
      if (kind == Kind::kFigure)
        res.set_header("Content-Disposition", "attachment; filename=\"" + figure_name(r, q.index) + "\"");
    } catch (const Superseded& e) {
      answer_error(res, 409, e.what());
    } catch (const std::out_of_range& e) {
      answer_error(res, 404, e.what());
    } catch (const std::invalid_argument& e) {
      answer_error(res, 400, e.what());
    }
  };
  const std::string P = kPointPrefix;
  http_->Get(P + "/api/frame",
             [serve_image](const Request& req, Response& res) { serve_image(req, res, Kind::kFrame); });
  http_->Get(P + "/api/figure",
             [serve_image](const Request& req, Response& res) { serve_image(req, res, Kind::kFigure); });
}

// Running and pausing a live case, and making a movie.
void ViewServer::control_routes() {
  using httplib::Request;
  using httplib::Response;
  const std::string P = kPointPrefix;
  const auto control = [this](const Request& req, Response& res, bool run) {
    const auto v = view_of(req);
    if (!v->live) return answer_error(res, 409, "these are saved states: there is no run to start or pause");
    if (run)
      v->live->resume();
    else
      v->live->pause();
    res.set_content(status_json(*v, true), "application/json");
  };
  http_->Post(P + "/api/run", [control](const Request& req, Response& res) { control(req, res, true); });
  http_->Post(P + "/api/pause", [control](const Request& req, Response& res) { control(req, res, false); });

  http_->Post(P + "/api/movie", [this](const Request& req, Response& res) {
    const auto v = view_of(req);
    try {
      const FrameRequest q = parse_frame_request(Kind::kMovie, req.params, v->source.count());
      if (v->source.count() == 0) return answer_error(res, 409, "there are no frames yet");
      if (!v->movie.start(q)) return answer_error(res, 409, "a movie is being made already");
      res.status = 202;
      res.set_content(status_json(*v, true), "application/json");
    } catch (const BadRequest& e) {
      answer_error(res, 400, e.what());
    }
  });
  http_->Get(P + "/api/movie", [this](const Request& req, Response& res) {
    res.set_content(status_json(*view_of(req), true), "application/json");
  });
  http_->Get(P + "/api/movie/file", [this](const Request& req, Response& res) {
    const auto v = view_of(req);
    const std::string path = v->movie.path();
    if (path.empty()) return answer_error(res, 404, "no movie has been finished yet");
    send_file(res, path, "video/mp4", v->movie.status().file);
  });
}

// The study's page, its points' pages, its table and figures, its actions.
void ViewServer::study_routes() {
  using httplib::Request;
  using httplib::Response;
  http_->Get("/", [](const Request&, Response& res) { res.set_content(kStudyPage, "text/html; charset=utf-8"); });
  http_->Get("/point/([^/]+)",
             [](const Request& req, Response& res) { res.set_redirect("/point/" + req.matches[1].str() + "/"); });
  http_->Get("/point/([^/]+)/", [this](const Request& req, Response& res) {
    study_->point(req.matches[1].str());  // a 404 for a point without frames
    res.set_content(kViewPage, "text/html; charset=utf-8");
  });
  http_->Get("/point/([^/]+)/movies/([^/]+)", [this](const Request& req, Response& res) {
    const std::string file = req.matches[2].str();
    send_file(res, study_->movie(req.matches[1].str(), file).string(), "video/mp4", file);
  });
  http_->Get("/api/study", [this](const Request&, Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(study_->json().dump(), "application/json");
  });
  http_->Get("/api/study/plot", [this](const Request& req, Response& res) {
    run::SweepPlot sweep;
    try {
      sweep = study_->plot(sweep_plot_options(req.params));
    } catch (const std::exception& e) {  // a column the table lacks, nothing done yet, a size
      return answer_error(res, 400, e.what());
    }
    run::Json dots = run::Json::array();
    for (const run::SweepDot& d : sweep.dots) dots.push_back({ascii(d.point), std::lround(d.x), std::lround(d.y)});
    res.set_content(render::encode_png(sweep.plot.image, {{"Software", solver::software_name()}, {"Plot", "sweep"}}),
                    "image/png");
    res.set_header("X-Plot-Dots", dots.dump());
    res.set_header("Cache-Control", "no-store");
  });
  http_->Post("/api/study/retry", [this](const Request& req, Response& res) {
    if (!req.has_param("point")) return answer_error(res, 400, "retry: give point=NAME");
    res.status = 202;
    res.set_content(study_->retry(req.get_param_value("point")).dump(), "application/json");
  });
  http_->Post("/api/study/run", [this](const Request&, Response& res) {
    res.status = 202;
    res.set_content(study_->run_pending().dump(), "application/json");
  });
}

}  // namespace ovaldem::view
