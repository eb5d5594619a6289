#include "apps/view/view_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include "apps/view/guarded_server.hpp"
#include "apps/view/page.hpp"  // generated: kViewPage, apps/view/page.html
#include "run/json_file.hpp"

namespace ovaldem::app {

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
  res.set_content(Json{{"error", reason}}.dump() + "\n", "application/json");
}

// A metadata value that is a number, or null.
Json metadata_number(const render::Metadata& m, const char* key) {
  try {
    return std::stod(render::metadata_value(m, key));
  } catch (const std::exception&) {
    return nullptr;
  }
}

// What the page needs of a frame beside its pixels (the X-Frame-Info header).
Json frame_info(const FrameRequest& q, const Rendered& r, std::size_t frames) {
  const Snapshot& s = *r.snapshot;
  const render::Metadata& m = r.metadata;
  std::istringstream cell(render::metadata_value(m, "CellPixels"));
  int c[4] = {0, 0, 0, 0};
  cell >> c[0] >> c[1] >> c[2] >> c[3];
  Json band = nullptr;
  if (r.band) {
    const double d = r.mean_diameter;
    band = {{"fwhm_d", r.band->fwhm / d}, {"w10_90_d", r.band->w10_90 / d}, {"erf_d", r.band->erf / d},
            {"centre_mm", 1e3 * r.band->centre}, {"jump_d", r.band->jump / d}};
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

// "localhost:8080" -> "localhost", "[::1]:80" -> "::1", "http://127.0.0.1:9" -> "127.0.0.1".
std::string host_part(std::string h) {
  if (const auto scheme = h.find("://"); scheme != std::string::npos) h = h.substr(scheme + 3);
  if (!h.empty() && h[0] == '[') return h.substr(1, h.find(']') - 1);
  if (std::count(h.begin(), h.end(), ':') == 1) h = h.substr(0, h.find(':'));
  return h;
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

// Compares every byte of the token whatever differs first, so that the
// answer's time tells nothing of how much of a guess was right.
bool same_token(const std::string& given, const std::string& token) {
  unsigned diff = given.size() != token.size();
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(token[i]) ^ static_cast<unsigned char>(i < given.size() ? given[i] : 0);
  return diff == 0;
}

// The value of cookie `name` in a Cookie header ("a=1; b=2"); "" when absent.
std::string cookie_value(const std::string& header, const std::string& name) {
  std::istringstream in(header);
  for (std::string item; std::getline(in, item, ';');) {
    item.erase(0, item.find_first_not_of(' '));
    if (item.size() > name.size() && item.compare(0, name.size(), name) == 0 && item[name.size()] == '=')
      return item.substr(name.size() + 1);
  }
  return "";
}

// What the server answers to, and whether the request carries options (the
// others refuse parameters rather than ignore them).
struct Endpoint {
  const char* method;
  const char* path;
  bool options;
};
constexpr Endpoint kEndpoints[] = {
    {"GET", "/", true},           {"GET", "/api/info", false},    {"GET", "/api/status", false},
    {"GET", "/api/events", false}, {"GET", "/api/frame", true},    {"GET", "/api/figure", true},
    {"POST", "/api/run", false},  {"POST", "/api/pause", false},  {"POST", "/api/movie", true},
    {"GET", "/api/movie", false}, {"GET", "/api/movie/file", false},
};

// 405 for a known path with the wrong method, 400 for parameters where
// none are taken; else on to the routes (which answer 404 for the rest).
httplib::Server::HandlerResponse check_endpoint(const httplib::Request& req, httplib::Response& res) {
  const std::string method = req.method == "HEAD" ? "GET" : req.method;
  const Endpoint* known = nullptr;
  for (const Endpoint& e : kEndpoints)
    if (req.path == e.path) {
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

// A file name of our own making for a downloaded figure.
std::string figure_name(const Rendered& r, std::size_t index) {
  return file_stem(r.snapshot->case_name) + "-" + std::to_string(index) + "-" +
         render::metadata_value(r.metadata, "Quantity") + ".png";
}

}  // namespace

bool is_loopback_host(const std::string& host) { return is_loopback(host_part(host)); }

std::string random_token() {
  unsigned char bytes[32];
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  if (!urandom.read(reinterpret_cast<char*>(bytes), sizeof bytes))
    throw std::runtime_error("cannot read /dev/urandom for the viewer's token (give one with --token)");
  std::string hex;
  for (const unsigned char b : bytes) {
    char digits[3];
    std::snprintf(digits, sizeof digits, "%02x", b);
    hex += digits;
  }
  return hex;
}

bool is_valid_token(const std::string& token) {
  return token.size() >= 16 && token.size() <= 256 && std::all_of(token.begin(), token.end(), [](char ch) {
           return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.' || ch == '_' || ch == '~';
         });
}

ViewServer::ViewServer(FrameSource& source, LiveRun* live, std::string out_dir, std::string token)
    : source_(source), live_(live), renderer_(source), movie_(source, std::move(out_dir)),
      http_(std::make_unique<GuardedServer>(kMaxHttpThreads)), token_(std::move(token)) {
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
  http_->set_keep_alive_timeout(2);  // an idle kept-alive connection waits in reception this long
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

std::string ViewServer::status_json(bool with_renders) const {
  Json j = {{"frames", source_.count()}};
  if (with_renders) j["renders"] = renderer_.renders();
  if (live_) {
    const LiveRun::Status s = live_->status();
    j["generation"] = s.generation;
    j["run"] = {{"state", to_string(s.state)}, {"stage", s.stage}, {"fraction", s.fraction}, {"message", s.message}};
  } else {
    j["generation"] = 0;
    j["run"] = nullptr;
  }
  const MovieJob::Status m = movie_.status();
  j["movie"] = {{"state", to_string(m.state)}, {"done", m.done}, {"total", m.total}, {"file", m.file}, {"error", m.error}};
  return j.dump();
}

void ViewServer::routes() {
  guard_routes();
  info_routes();
  image_routes();
  control_routes();
}

// Errors as JSON, the token and loopback checks before any route, and an
// exception as a 500 naming it.
void ViewServer::guard_routes() {
  using httplib::Request;
  using httplib::Response;
  http_->set_error_handler(httplib::Server::HandlerWithResponse([](const Request& req, Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    answer_error(res, res.status, res.status == 404 ? "no such endpoint: " + ascii(req.method + " " + req.path)
                                                    : "malformed request");
    return httplib::Server::HandlerResponse::Handled;
  }));
  // Served on loopback, the viewer answers only requests addressed to
  // loopback (no DNS rebinding: a page of another site cannot read frames)
  // and takes POSTs only from its own pages (no cross-site Run or Pause).
  http_->set_pre_routing_handler([this](const Request& req, Response& res) {
    if (!authorized(req, res)) {
      answer_error(res, 401, "this viewer needs its token: open the address it printed at start (/?token=...), "
                             "or send the header 'Authorization: token T'");
      res.set_header("WWW-Authenticate", "token");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!loopback_) return check_endpoint(req, res);
    const std::string host = req.get_header_value("Host");
    if (!is_loopback(host_part(host))) {
      answer_error(res, 403, "Host '" + ascii(host.substr(0, 80)) + "' is not this viewer: it serves loopback only "
                             "(start it with --host to serve beyond)");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.method == "POST" && req.has_header("Origin") && !is_loopback(host_part(req.get_header_value("Origin")))) {
      answer_error(res, 403, "cross-site request refused");
      return httplib::Server::HandlerResponse::Handled;
    }
    return check_endpoint(req, res);
  });
  http_->set_exception_handler([](const Request&, Response& res, std::exception_ptr e) {
    try {
      std::rethrow_exception(e);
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
  http_->Get("/", [](const Request&, Response& res) { res.set_content(kViewPage, "text/html; charset=utf-8"); });

  http_->Get("/api/info", [this](const Request&, Response& res) {
    Json quantities = Json::array();
    for (const std::string& key : render::quantity_keys())
      quantities.push_back({{"key", key}, {"label", render::info(render::parse_quantity(key)).label}});
    const Json info = {{"title", source_.title()},
                       {"live", live_ != nullptr},
                       {"frames", source_.count()},
                       {"quantities", quantities},
                       {"colormaps", {"viridis", "coolwarm", "grey"}},
                       {"limits", {{"frame_side", kMaxFrameSide}, {"movie_width", kMaxMovieWidth}, {"zoom", render::kMaxZoom}}}};
    res.set_content(info.dump(), "application/json");
  });

  http_->Get("/api/status", [this](const Request&, Response& res) { res.set_content(status_json(true), "application/json"); });

  http_->Get("/api/events", [this](const Request&, Response& res) {
    if (++streams_ > kMaxEventStreams) {
      --streams_;
      answer_error(res, 503, "too many event streams are open");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    // Sends the status whenever it changes (checked five times a second),
    // and a comment every 10 s so that a vanished client is noticed.
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, last = std::string(), quiet = 0](std::size_t, httplib::DataSink& sink) mutable {
          for (int waited = 0; !stopping_; ++waited) {
            const std::string now = status_json(false);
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

}

// Frames for the page and figures to download.
void ViewServer::image_routes() {
  using httplib::Request;
  using httplib::Response;
  const auto serve_image = [this](const Request& req, Response& res, Kind kind) {
    FrameRequest q;
    std::future<Rendered> pending;
    try {
      q = parse_frame_request(kind, req.params, source_.count());
      // A client without an id is its connection (an id has no '.' or ':'),
      // not its address: the pages behind one SSH tunnel share an address.
      if (kind == Kind::Frame && q.client.empty()) q.client = req.remote_addr + ":" + std::to_string(req.remote_port);
      pending = renderer_.submit(q);
    } catch (const BadRequest& e) {
      return answer_error(res, 400, e.what());
    } catch (const Busy& e) {
      return answer_error(res, 503, e.what());
    }
    try {
      const Rendered r = pending.get();
      res.set_content(r.png, "image/png");
      // Headers carry ASCII only: the rest as JSON's \u escapes.
      res.set_header("X-Frame-Info", frame_info(q, r, source_.count()).dump(-1, ' ', /*ensure_ascii=*/true));
      res.set_header("Cache-Control", "no-store");
      if (kind == Kind::Figure) res.set_header("Content-Disposition", "attachment; filename=\"" + figure_name(r, q.index) + "\"");
    } catch (const Superseded& e) {
      answer_error(res, 409, e.what());
    } catch (const std::out_of_range& e) {
      answer_error(res, 404, e.what());
    } catch (const std::invalid_argument& e) {
      answer_error(res, 400, e.what());
    }
  };
  http_->Get("/api/frame", [serve_image](const Request& req, Response& res) { serve_image(req, res, Kind::Frame); });
  http_->Get("/api/figure", [serve_image](const Request& req, Response& res) { serve_image(req, res, Kind::Figure); });

}

// Running and pausing a live case, and making a movie.
void ViewServer::control_routes() {
  using httplib::Request;
  using httplib::Response;
  const auto control = [this](Response& res, bool run) {
    if (!live_) return answer_error(res, 409, "these are saved states: there is no run to start or pause");
    if (run) live_->resume();
    else live_->pause();
    res.set_content(status_json(true), "application/json");
  };
  http_->Post("/api/run", [control](const Request&, Response& res) { control(res, true); });
  http_->Post("/api/pause", [control](const Request&, Response& res) { control(res, false); });

  http_->Post("/api/movie", [this](const Request& req, Response& res) {
    try {
      const FrameRequest q = parse_frame_request(Kind::Movie, req.params, source_.count());
      if (source_.count() == 0) return answer_error(res, 409, "there are no frames yet");
      if (!movie_.start(q)) return answer_error(res, 409, "a movie is being made already");
      res.status = 202;
      res.set_content(status_json(true), "application/json");
    } catch (const BadRequest& e) {
      answer_error(res, 400, e.what());
    }
  });
  http_->Get("/api/movie", [this](const Request&, Response& res) { res.set_content(status_json(true), "application/json"); });
  http_->Get("/api/movie/file", [this](const Request&, Response& res) {
    const std::string path = movie_.path();
    if (path.empty()) return answer_error(res, 404, "no movie has been finished yet");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in) return answer_error(res, 500, "cannot read the movie");
    res.set_content(bytes.str(), "video/mp4");
    res.set_header("Content-Disposition", "attachment; filename=\"" + movie_.status().file + "\"");
  });
}

}  // namespace ovaldem::app
