// The viewer over HTTP (apps/view): every endpoint with valid and malformed
// requests, served from inside this process. The states are the tiny case's
// (the cli.run_tiny_case fixture); the live run is the same case.

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "run/case_file.hpp"
#include "apps/view/view_server.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "render/video_encoder.hpp"
#include "solver/state_io.hpp"
#include "solver/strain_window.hpp"

namespace ovaldem::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ovaldem-test-view-" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

render::PngFile decode(const std::string& bytes, const std::string& name) {
  const fs::path path = scratch("png") / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return render::read_png(path.string());
}

// The figure as `ovaldem render` makes it: here, with a context of our own.
render::Figure render_directly(const Snapshot& s, const render::FigureOptions& o) {
  render::GlContext gl;
  render::EllipseRenderer renderer(gl);
  return render::render_figure(renderer, s, o);
}

// The first member named `key` in a JSON document, depth first in the
// document's order, as text: a string's characters, any other value as
// JSON ("" when absent or the text is not JSON).
std::string json_field(const std::string& json, const std::string& key) {
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(json, nullptr, /*allow_exceptions=*/false);
  std::function<const nlohmann::ordered_json*(const nlohmann::ordered_json&)> find =
      [&](const nlohmann::ordered_json& j) -> const nlohmann::ordered_json* {
    if (j.is_object())
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (it.key() == key) return &*it;
        if (const auto* inner = find(*it)) return inner;
      }
    if (j.is_array())
      for (const auto& v : j)
        if (const auto* inner = find(v)) return inner;
    return nullptr;
  };
  const nlohmann::ordered_json* v = find(doc);
  if (!v) return "";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

// A server on a free loopback port, serving on its own thread.
class Served {
 public:
  Served(FrameSource& source, LiveRun* live, std::string token = {})
      : server_(source, live, scratch("movies").string(), std::move(token)) {
    port_ = server_.bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_.serve(); });
  }
  ~Served() {
    server_.stop();
    thread_.join();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(60);
    return c;
  }
  ViewServer& server() { return server_; }
  int port() const { return port_; }

 private:
  ViewServer server_;
  int port_ = 0;
  std::thread thread_;
};

// A bare TCP connection, for the clients httplib's would not be: those that
// never finish a request, say nothing, or drop a stream.
class RawClient {
 public:
  explicit RawClient(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd_ < 0 || ::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
      throw std::runtime_error("cannot connect to port " + std::to_string(port));
  }
  RawClient(const RawClient&) = delete;
  ~RawClient() { ::close(fd_); }
  void send(const std::string& text) { ASSERT_EQ(::send(fd_, text.data(), text.size(), MSG_NOSIGNAL), static_cast<ssize_t>(text.size())); }
  // What arrives until `end` has come, the server closes, or `seconds` pass.
  std::string read_until(const std::string& end, double seconds) {
    std::string got;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    while (got.find(end) == std::string::npos && wait_readable(deadline)) {
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      got.append(buf, static_cast<std::size_t>(n));
    }
    return got;
  }
  // Seconds from now until the server closes the connection (at most `limit`).
  double seconds_to_close(double limit) {
    const auto t0 = Clock::now();
    const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
    while (wait_readable(deadline)) {
      char buf[4096];
      if (::recv(fd_, buf, sizeof buf, 0) <= 0) break;
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

 private:
  bool wait_readable(Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    return left > 0 && ::poll(&p, 1, static_cast<int>(left)) == 1;
  }
  int fd_;
};

int thread_count() {
  const auto tasks = fs::directory_iterator("/proc/self/task");
  return static_cast<int>(std::distance(fs::begin(tasks), fs::end(tasks)));
}

// A line of /proc/self/status in kB ("VmHWM": the peak resident set).
long proc_status_kb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  return -1;
}

template <class Predicate>
std::string wait_for_status(httplib::Client& c, Predicate done, int seconds) {
  std::string status;
  for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(seconds);) {
    status = c.Get("/api/status")->body;
    if (done(status)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

class View : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { states_ = new StateDirectory(OVALDEM_TINY_STATES); }
  static void TearDownTestSuite() {
    delete states_;
    fs::remove_all(scratch("").parent_path());
  }
  static StateDirectory* states_;
};
StateDirectory* View::states_ = nullptr;

TEST_F(View, PageIsSelfContained) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(r->body.find("<title>ovaldem view</title>"), std::string::npos);
  for (const char* external : {"src=\"http", "href=\"http", "src=\"//", "href=\"//", "@import", "url(http"})
    EXPECT_EQ(r->body.find(external), std::string::npos) << external;
}

TEST_F(View, InfoAndStatusDescribeTheStates) {
  Served s(*states_, nullptr);
  const auto info = s.client().Get("/api/info");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->status, 200);
  EXPECT_EQ(json_field(info->body, "title"), "tiny-shear");
  EXPECT_EQ(json_field(info->body, "live"), "false");
  EXPECT_EQ(json_field(info->body, "frames"), std::to_string(states_->count()));
  bool coordination = false;
  const nlohmann::json parsed = nlohmann::json::parse(info->body);
  for (const auto& q : parsed["quantities"]) coordination |= q["key"] == "coordination";
  EXPECT_TRUE(coordination) << info->body;
  const auto status = s.client().Get("/api/status");
  ASSERT_TRUE(status);
  EXPECT_EQ(json_field(status->body, "run"), "null");
  EXPECT_EQ(json_field(status->body, "state"), "idle");  // the movie job
}

TEST_F(View, FrameFitsTheBoxAndEqualsTheFigureRenderedDirectly) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/frame?index=1&width=900&height=700&color=rotation&cmap=coolwarm&arrows=1");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  const std::string info = r->get_header_value("X-Frame-Info");
  const render::PngFile png = decode(r->body, "frame.png");
  EXPECT_LE(png.image.width, 900);
  EXPECT_LE(png.image.height, 700);
  EXPECT_GT(png.image.height, 650);  // the tall specimen fills the height
  EXPECT_EQ(json_field(info, "index"), "1");
  EXPECT_EQ(json_field(info, "width"), std::to_string(png.image.width));
  EXPECT_EQ(render::metadata_value(png.text, "Quantity"), "rotation");
  EXPECT_EQ(render::metadata_value(png.text, "Colormap"), "coolwarm");

  // The same figure made here, as `ovaldem render` makes it.
  render::FigureOptions o;
  o.width = std::stoi(json_field(info, "figure_width"));
  o.quantity = render::Quantity::Rotation;
  o.colormap = "coolwarm";
  o.arrows = true;
  const render::Figure direct = render_directly(*states_->frame(1), o);
  ASSERT_EQ(direct.image.width, png.image.width);
  ASSERT_EQ(direct.image.height, png.image.height);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb) << "the served frame differs from the direct render";
  EXPECT_EQ(render::metadata_value(direct.metadata, "RangeHigh"), render::metadata_value(png.text, "RangeHigh"));
}

// The force-chain toggle: the served frame with forces=1 and coloured by
// an element stress is the figure `ovaldem render --forces` makes.
TEST_F(View, ForceChainsAndStressColoursAreServed) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/frame?index=1&width=700&height=600&color=mean-stress&forces=1");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const render::PngFile png = decode(r->body, "frame.png");
  EXPECT_EQ(render::metadata_value(png.text, "Quantity"), "mean-stress");
  EXPECT_FALSE(render::metadata_value(png.text, "ForceCap").empty());
  render::FigureOptions o;
  o.width = std::stoi(json_field(r->get_header_value("X-Frame-Info"), "figure_width"));
  o.quantity = render::Quantity::MeanStress;
  o.forces = true;
  const render::Figure direct = render_directly(*states_->frame(1), o);
  ASSERT_EQ(direct.image.width, png.image.width);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb) << "the served frame differs from the direct render";
  o.forces = false;
  EXPECT_FALSE(render_directly(*states_->frame(1), o).image.rgb == png.image.rgb) << "no force chains drawn";
}

TEST_F(View, FrameInfoCarriesTheShearZoneOfTheParticles) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const std::string info = c.Get("/api/frame?index=2&width=600&height=600")->get_header_value("X-Frame-Info");
  const Snapshot& snap = *states_->frame(2);
  const double d = mean_diameter(snap);
  const BandWidth want = measure_band(displacement_profile(snap, d));
  EXPECT_NEAR(std::stod(json_field(info, "fwhm_d")), want.fwhm / d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "w10_90_d")), want.w10_90 / d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "erf_d")), want.erf / d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "mean_diameter_mm")), 1e3 * d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "jump_d")), want.jump / d, 1e-8);
}

TEST_F(View, MalformedFrameRequestsAreRefusedWithAReason) {
  Served s(*states_, nullptr);
  const std::string ok = "/api/frame?index=0&width=600&height=500";
  const struct {
    std::string query, reason;
  } cases[] = {
      {"/api/frame?index=0&width=600&height=500&foo=1", "unknown parameter 'foo'"},
      {"/api/frame?index=0&index=1&width=600&height=500", "given more than once"},
      {"/api/frame?index=3&width=600&height=500", "index=3: expected a whole number in 0..2"},
      {"/api/frame?index=one&width=600&height=500", "index=one"},
      {"/api/frame?index=-1&width=600&height=500", "index=-1"},
      {"/api/frame?width=600&height=500", "'index' is missing"},
      {"/api/frame?index=0&width=600", "'height' is missing"},
      {"/api/frame?index=0&width=100000&height=500", "width=100000"},
      {"/api/frame?index=0&width=600&height=500&color=pressure", "color=pressure: expected one of ux, uy"},
      {"/api/frame?index=0&width=600&height=500&cmap=jet", "cmap=jet"},
      {"/api/frame?index=0&width=600&height=500&lo=1", "give both lo and hi"},
      {"/api/frame?index=0&width=600&height=500&lo=2&hi=1", "lo must be below hi"},
      {"/api/frame?index=0&width=600&height=500&lo=nan&hi=1", "lo=nan"},
      {"/api/frame?index=0&width=600&height=500&zoom=0.5", "zoom=0.5"},
      {"/api/frame?index=0&width=600&height=500&zoom=100", "zoom=100"},
      {"/api/frame?index=0&width=600&height=500&zoom=2&cx=3", "give both cx and cy"},
      {"/api/frame?index=0&width=600&height=500&outline=yes", "outline=yes: expected 0 or 1"},
      {"/api/frame?index=0&width=600&height=500&dpi=300", "unknown parameter 'dpi'"},
      {"/api/frame?index=0&width=600&height=500&cx=" + std::string(100, '1') + "&cy=1", "too long"},
  };
  httplib::Client c = s.client();
  for (const auto& k : cases) {
    const auto r = c.Get(k.query);
    ASSERT_TRUE(r) << k.query;
    EXPECT_EQ(r->status, 400) << k.query;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/json") << k.query;
    EXPECT_NE(r->body.find(k.reason), std::string::npos) << k.query << " -> " << r->body;
  }
  const auto fine = c.Get(ok);
  ASSERT_TRUE(fine);
  EXPECT_EQ(fine->status, 200);
  const auto missing = c.Get("/api/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->body.find("no such endpoint: GET /api/nothing"), std::string::npos);
  const auto wrong_method = c.Get("/api/run");
  ASSERT_TRUE(wrong_method);
  EXPECT_EQ(wrong_method->status, 405);
  EXPECT_NE(wrong_method->body.find("GET /api/run: use POST"), std::string::npos) << wrong_method->body;
  EXPECT_EQ(wrong_method->get_header_value("Allow"), "POST");
  EXPECT_EQ(c.Post("/api/frame?index=0&width=600&height=500")->status, 405);
  for (const char* no_options : {"/api/info?x=1", "/api/status?verbose=1", "/api/movie/file?name=/etc/passwd"}) {
    const auto r = c.Get(no_options);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << no_options;
    EXPECT_NE(r->body.find("takes no parameters"), std::string::npos) << r->body;
  }
  const auto long_uri = c.Get("/api/frame?index=0&width=600&height=500&x=" + std::string(9000, 'a'));
  ASSERT_TRUE(long_uri);
  EXPECT_EQ(long_uri->status, 414);
  const auto big_body = c.Post("/api/movie", std::string(10000, 'x'), "text/plain");
  ASSERT_TRUE(big_body);
  EXPECT_EQ(big_body->status, 413);
}

TEST_F(View, OtherSitesCannotReadOrDrive) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto rebound = c.Get("/api/info", {{"Host", "evil.example:8080"}});
  ASSERT_TRUE(rebound);
  EXPECT_EQ(rebound->status, 403);
  EXPECT_NE(rebound->body.find("Host 'evil.example:8080' is not this viewer"), std::string::npos) << rebound->body;
  const auto cross = c.Post("/api/movie?width=400", {{"Origin", "http://evil.example"}}, "", "text/plain");
  ASSERT_TRUE(cross);
  EXPECT_EQ(cross->status, 403);
  EXPECT_NE(cross->body.find("cross-site request refused"), std::string::npos);
  for (const char* host : {"localhost:9000", "127.0.0.1", "[::1]:8080"}) {  // tunnels forward other ports
    const auto ok = c.Get("/api/status", {{"Host", host}});
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->status, 200) << host;
  }
  const auto same_site = c.Post("/api/pause", {{"Origin", "http://localhost:9000"}}, "", "text/plain");
  ASSERT_TRUE(same_site);
  EXPECT_EQ(same_site->status, 409);  // reached the handler: no run to pause
}

// A token, as beyond loopback (the CLI makes one there). This machine has no
// other interface, so the server with a token is bound to 127.0.0.1: the
// token checks are the same, the loopback Host and Origin checks come on top.
TEST_F(View, ATokenIsRequiredOfEveryRequest) {
  const std::string token = random_token();
  ASSERT_EQ(token.size(), 64u);
  EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos) << token;
  EXPECT_NE(random_token(), token);
  // Everything the server prints while refusing and serving (a lambda, so
  // that a failed ASSERT still ends the capture and shows).
  const auto session = [&] {
    Served s(*states_, nullptr, token);
    httplib::Client c = s.client();
    const std::string cookie = "ovaldem_token_" + std::to_string(s.port());
    const std::pair<std::string, std::string> requests[] = {
        {"GET", "/"}, {"GET", "/api/info"}, {"GET", "/api/status"}, {"GET", "/api/events"},
        {"GET", "/api/frame?index=0&width=400&height=400"}, {"GET", "/api/figure?index=0&width=400"},
        {"POST", "/api/run"}, {"POST", "/api/pause"}, {"POST", "/api/movie?width=100"}, {"GET", "/api/movie"},
        {"GET", "/api/movie/file"}, {"GET", "/api/nothing"}};
    // The answer (of an event stream: its head and first event).
    const auto send = [&](const std::pair<std::string, std::string>& q,
                          const httplib::Headers& h) -> std::optional<httplib::Response> {
      if (q.first == "POST") {
        const auto r = c.Post(q.second.c_str(), h, "", "text/plain");
        return r ? std::optional(*r) : std::nullopt;
      }
      httplib::Response got;
      const auto r = c.Get(
          q.second.c_str(), h,
          [&](const httplib::Response& head) {
            got = head;
            return true;
          },
          [&](const char* data, std::size_t n) {
            got.body.append(data, n);
            return q.second != "/api/events" || got.body.find("\n\n") == std::string::npos;
          });
      return r || !got.body.empty() ? std::optional(got) : std::nullopt;
    };
    std::string wrong = token;
    wrong[40] = wrong[40] == '0' ? '1' : '0';
    const httplib::Headers refused[] = {
        {},
        {{"Authorization", "token " + wrong}},
        {{"Authorization", "token " + token.substr(0, 32)}},  // other lengths
        {{"Authorization", "token " + token + "0"}},
        {{"Authorization", token}},
        {{"Cookie", cookie + "=" + wrong}},
        {{"Cookie", "ovaldem_token_1=" + token}},  // another viewer's
    };
    for (const auto& q : requests)
      for (const httplib::Headers& h : refused) {
        const auto r = send(q, h);
        ASSERT_TRUE(r) << q.second;
        EXPECT_EQ(r->status, 401) << q.first << " " << q.second;
        EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
        EXPECT_EQ(json_field(r->body, "error").rfind("this viewer needs its token", 0), 0u) << r->body;
        EXPECT_FALSE(r->has_header("Set-Cookie"));
      }
    for (const std::string& query : {"/?token=" + wrong, "/?token=" + token.substr(1), "/api/status?token=" + token}) {
      const auto r = c.Get(query.c_str());
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 401) << query;  // in the query only on the page, and only the right one
    }

    const auto page = c.Get(("/?token=" + token).c_str());
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<title>ovaldem view</title>"), std::string::npos);
    const std::string set = page->get_header_value("Set-Cookie");
    EXPECT_EQ(set.rfind(cookie + "=" + token + ";", 0), 0u) << set;
    EXPECT_NE(set.find("; HttpOnly"), std::string::npos) << set;
    EXPECT_NE(set.find("; SameSite=Strict"), std::string::npos) << set;
    EXPECT_NE(set.find("; Path=/"), std::string::npos) << set;

    // The cookie alone (as the browser sends it, among others), or the header.
    for (const httplib::Headers& h : {httplib::Headers{{"Cookie", "theme=dark; " + cookie + "=" + token}},
                                      httplib::Headers{{"Authorization", "token " + token}}})
      for (const auto& q : requests) {
        const auto r = send(q, h);
        ASSERT_TRUE(r) << q.second;
        EXPECT_NE(r->status, 401) << q.first << " " << q.second << ": " << r->body;
        if (q.second == "/api/status" || q.second.rfind("/api/frame", 0) == 0) {
          EXPECT_EQ(r->status, 200) << q.second;
        }
      }
    const auto other_host = c.Get("/api/info", {{"Authorization", "token " + token}, {"Host", "evil.example"}});
    ASSERT_TRUE(other_host);
    EXPECT_EQ(other_host->status, 403);  // the loopback checks still apply
  };
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  session();
  const std::string printed = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  if (HasFailure()) std::fputs(printed.c_str(), stdout);  // gtest's own messages were captured too
  EXPECT_EQ(printed.find(token), std::string::npos) << "the server printed its token";
  EXPECT_EQ(printed.find(token.substr(0, 16)), std::string::npos) << "the server printed part of its token";

  ViewServer open(*states_, nullptr, scratch("movies").string());
  EXPECT_THROW(open.bind("0.0.0.0", 0), std::invalid_argument);  // never beyond loopback without a token
  EXPECT_THROW(ViewServer(*states_, nullptr, scratch("movies").string(), "short"), std::invalid_argument);
  EXPECT_TRUE(is_valid_token("a-given.token_of~20"));
  EXPECT_FALSE(is_valid_token("sixteen chars ok"));  // spaces cannot go into a cookie
}

TEST_F(View, ZoomKeepsTheFrameAndShowsAQuarterOfTheCell) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto whole = c.Get("/api/frame?index=2&width=800&height=800");
  const auto zoomed = c.Get("/api/frame?index=2&width=800&height=800&zoom=4&cx=15&cy=20");
  ASSERT_TRUE(whole && zoomed);
  ASSERT_EQ(zoomed->status, 200) << zoomed->body;
  const std::string a = whole->get_header_value("X-Frame-Info"), b = zoomed->get_header_value("X-Frame-Info");
  EXPECT_EQ(json_field(a, "width"), json_field(b, "width"));
  EXPECT_EQ(json_field(a, "height"), json_field(b, "height"));
  double u[4], w[4];
  std::sscanf(json_field(a, "window_mm").c_str(), "[%lf,%lf,%lf,%lf]", &u[0], &u[1], &u[2], &u[3]);
  std::sscanf(json_field(b, "window_mm").c_str(), "[%lf,%lf,%lf,%lf]", &w[0], &w[1], &w[2], &w[3]);
  EXPECT_EQ(u[0], 0.0);  // the whole 30 mm cell unzoomed
  EXPECT_NEAR(u[1], 30.0, 1e-9);
  EXPECT_NEAR(w[3] - w[2], 0.25 * (u[3] - u[2]), 1e-6);
  EXPECT_NEAR(w[1] - w[0], 7.5, 1e-6);
  EXPECT_NEAR(0.5 * (w[0] + w[1]), 15.0, 1e-6);
  EXPECT_NEAR(0.5 * (w[2] + w[3]), 20.0, 1e-6);
  EXPECT_NE(whole->body, zoomed->body);
}

TEST_F(View, StressPanelJoinsTheFrameInsideTheBox) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/frame?index=2&width=1000&height=600&panel=1");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const std::string info = r->get_header_value("X-Frame-Info");
  EXPECT_EQ(json_field(info, "panel"), "true");
  const render::PngFile png = decode(r->body, "panel.png");
  EXPECT_LE(png.image.width, 1000);
  EXPECT_GT(png.image.width, std::stoi(json_field(info, "figure_width")) + 300);
}

// Issue 19: the band's evolution beside the stress panel. The curves are
// the particles' widths of the frames up to the one shown (as `ovaldem band
// STATES`), and the served frame is the stress-panel frame with the band
// panel joined by the same code (a box wide enough that both frames are as
// tall as the box allows, so the figure is the same).
TEST_F(View, BandPanelShowsTheWidthsUpToTheFrameBesideTheStressPanel) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto one = c.Get("/api/frame?index=2&width=4000&height=600&panel=1");
  const auto two = c.Get("/api/frame?index=2&width=4000&height=600&panel=1&band=1");
  ASSERT_TRUE(one && two);
  ASSERT_EQ(two->status, 200) << two->body;
  const std::string info = two->get_header_value("X-Frame-Info");
  EXPECT_EQ(json_field(info, "band_panel"), "true");
  EXPECT_EQ(json_field(one->get_header_value("X-Frame-Info"), "band_panel"), "false");
  const render::BandHistory h = states_->band_history(2);
  ASSERT_EQ(h.fwhm.x.size(), 2u);  // frames 1 and 2: frame 0 is before the shear
  for (std::size_t k = 0; k < 2; ++k) {
    const Snapshot& snap = *states_->frame(k + 1);
    const double d = mean_diameter(snap);
    const BandWidth want = measure_band(displacement_profile(snap, d));
    EXPECT_NEAR(h.fwhm.x[k], 100.0 * snap.gamma, 1e-12);
    EXPECT_NEAR(h.fwhm.y[k], want.fwhm / d, 1e-12);
    EXPECT_NEAR(h.w10_90.y[k], want.w10_90 / d, 1e-12);
    EXPECT_NEAR(h.erf.y[k], want.erf / d, 1e-12);
    EXPECT_NEAR(h.centre.y[k], (want.centre - snap.y_bottom) / d, 1e-12);
  }
  const render::PngFile with_stress = decode(one->body, "stress.png");
  const render::PngFile with_both = decode(two->body, "band.png");
  const render::Image expected = render::with_band_panel(
      with_stress.image, std::stoi(json_field(info, "figure_width")), h, states_->band_axes());
  ASSERT_EQ(with_both.image.width, expected.width);
  ASSERT_EQ(with_both.image.height, expected.height);
  EXPECT_TRUE(with_both.image.rgb == expected.rgb) << "the band panel is not the history drawn beside the frame";
  // In a box that width-limits the frame, both panels still fit it.
  const auto boxed = c.Get("/api/frame?index=2&width=1200&height=600&panel=1&band=1");
  const render::PngFile small = decode(boxed->body, "boxed.png");
  EXPECT_LE(small.image.width, 1200);
  EXPECT_GT(small.image.width, std::stoi(json_field(boxed->get_header_value("X-Frame-Info"), "figure_width")) + 400);
}

TEST_F(View, FigureIsADownloadWithTheMetadataOfRender) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/figure?index=2&width=1200&dpi=150&zoom=2&cx=10&cy=10");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Disposition"), "attachment; filename=\"state_00002-2-ux.png\"");
  const render::PngFile png = decode(r->body, "figure.png");
  EXPECT_EQ(png.image.width, 1200);
  EXPECT_EQ(png.dpi, 150);
  render::FigureOptions o;
  o.width = 1200;
  o.zoom = 2.0;
  o.centre = std::pair{0.010, 0.010};
  const render::Figure direct = render_directly(*states_->frame(2), o);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb);
  EXPECT_EQ(direct.metadata, png.text);  // every key and value, in order
  const auto bad = s.client().Get("/api/figure?index=2&width=1200&dpi=0");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
}

// An incremental field (issue 27): the frame over the window before it, as
// `ovaldem render --color-by dux` draws it, its window in the metadata; a
// window out of range is refused.
TEST_F(View, DuxFigureIsTheFrameOverItsWindow) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/figure?index=2&width=800&color=dux&window=0.005");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const render::PngFile png = decode(r->body, "figure.png");
  render::FigureOptions o;
  o.width = 800;
  o.quantity = render::Quantity::Dux;
  const Snapshot start = *states_->frame(1), end = *states_->frame(2);
  ASSERT_TRUE(start.has_reference && end.gamma - start.gamma > 0.99 * 0.005) << "the tiny case's states are 0.5% apart";
  const render::Figure direct =
      render_directly(incremental(end, window_start(start, "frame 1"), 0.005, "frame 2"), o);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb);
  EXPECT_EQ(render::metadata_value(png.text, "WindowStartState"), "frame 1");
  EXPECT_EQ(render::metadata_value(png.text, "WindowStrain"), "0.0050000000000000001");
  const auto bad = s.client().Get("/api/figure?index=2&width=800&color=dux&window=5");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
}

// One page (one client id) asking fast is coalesced; requests without an id
// are each their connection's, so none supersedes another.
TEST_F(View, FastRequestsOfOnePageAreCoalescedNotQueued) {
  Served s(*states_, nullptr);
  for (const std::string client : {"&client=page-1", ""}) {
    const long before = s.server().renders();
    const int requests = client.empty() ? 10 : 40;
    std::atomic<int> rendered{0}, superseded{0}, other{0};
    std::vector<std::thread> clients;
    for (int k = 0; k < requests; ++k)
      clients.emplace_back([&, k] {
        const auto r = s.client().Get("/api/frame?index=" + std::to_string(k % 3) + "&width=1600&height=1600&zoom=" +
                                      std::to_string(1.0 + 0.05 * k) + client);
        if (r && r->status == 200) ++rendered;
        else if (r && r->status == 409 && r->body.find("superseded") != std::string::npos) ++superseded;
        else ++other;
      });
    for (std::thread& t : clients) t.join();
    std::printf("%d requests%s: %d rendered, %d superseded\n", requests, client.empty() ? " without an id" : " of one page",
                rendered.load(), superseded.load());
    EXPECT_EQ(other, 0);
    EXPECT_EQ(rendered + superseded, requests);
    EXPECT_EQ(s.server().renders() - before, rendered);  // nothing rendered that nobody got
    if (client.empty()) {
      EXPECT_EQ(superseded, 0);
    } else {
      EXPECT_GT(superseded, 0);
      EXPECT_GE(rendered, 1);
    }
  }
  const auto bad = s.client().Get("/api/frame?index=0&width=400&height=400&client=a:b");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(bad->body.find("client=a:b: expected letters, digits"), std::string::npos) << bad->body;
}

// Every waiting frame holds an HTTP thread: the clients waiting are bounded,
// a client already waiting may still ask again, and figures wait apart.
TEST_F(View, WaitingClientsAreBounded) {
  RenderWorker worker(*states_);
  FrameRequest q;
  q.box_width = q.box_height = 1600;
  std::vector<std::future<Rendered>> pending;
  int busy = 0;
  for (std::size_t k = 0; k < RenderWorker::kMaxWaitingClients + 6; ++k) {
    q.client = "client-" + std::to_string(k);
    try {
      pending.push_back(worker.submit(q));
    } catch (const Busy& e) {
      EXPECT_GE(k, RenderWorker::kMaxWaitingClients) << "refused with fewer than the most clients waiting";
      EXPECT_NE(std::string(e.what()).find("too many clients are waiting"), std::string::npos);
      ++busy;
    }
  }
  EXPECT_GE(busy, 4) << "the render thread cannot have taken more than two while these were asked";
  q.client = "client-" + std::to_string(RenderWorker::kMaxWaitingClients - 1);  // still waiting: supersedes
  EXPECT_NO_THROW(pending.push_back(worker.submit(q)));
  FrameRequest figure;
  figure.kind = FrameRequest::Kind::Figure;
  figure.view.figure.width = 400;
  EXPECT_NO_THROW(pending.push_back(worker.submit(figure)));
  int rendered = 0, superseded = 0;
  for (auto& p : pending) {
    try {
      p.get();
      ++rendered;
    } catch (const Superseded&) {
      ++superseded;
    }
  }
  EXPECT_EQ(superseded, 1);
  EXPECT_EQ(rendered, static_cast<int>(pending.size()) - 1);
}

// Clients take turns: a client asking again keeps its place in the queue
// (its turn is not lost by asking for a newer view, nor won by asking often).
TEST_F(View, AClientAskingAgainKeepsItsTurn) {
  RenderWorker worker(*states_);
  FrameRequest q;
  q.box_width = q.box_height = 1600;
  const auto ask = [&](const std::string& client, double zoom) {
    q.client = client;
    q.view.figure.zoom = zoom;
    return worker.submit(q);
  };
  std::future<Rendered> a = ask("a", 1.0), b1 = ask("b", 1.0), c = ask("c", 1.0), b2 = ask("b", 2.0);
  EXPECT_THROW(b1.get(), Superseded);
  c.wait();
  EXPECT_EQ(b2.wait_for(std::chrono::seconds(0)), std::future_status::ready) << "c was rendered before b, who came first";
  for (auto* f : {&a, &b2, &c}) EXPECT_NO_THROW(f->get());
}

// The viewer under load, on loopback, in bounded loops: 50 event streams
// opened and dropped; then, while 8 clients hang in the middle of a request
// and 4 connect and say nothing, 20 pages ask for 25 frames each in a burst
// (5 connections at a time each) and /api/status is asked all along.
TEST_F(View, UnderLoadEveryPageGetsFramesAndStatusStaysQuick) {
  Served s(*states_, nullptr);
  ASSERT_EQ(s.client().Get("/api/frame?index=0&width=400&height=400")->status, 200);  // the GL context is up
  const int threads_before = thread_count();
  const long renders_before = s.server().renders();

  // Event streams: 10 waves of 5 pages, each page leaving after its first
  // event. Every wave gets kMaxEventStreams streams only if the pages
  // gone before have given theirs back.
  const auto streams_released = [&] {
    for (const auto t0 = Clock::now(); s.server().event_streams() > 0 && Clock::now() - t0 < std::chrono::seconds(3);)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return s.server().event_streams() == 0;
  };
  int streams_served = 0, streams_refused = 0;
  for (int wave = 0; wave < 10; ++wave) {
    std::vector<std::unique_ptr<RawClient>> pages;
    for (int k = 0; k < 5; ++k) {
      pages.push_back(std::make_unique<RawClient>(s.port()));
      // (Connection: close, so that a 503 ends without the keep-alive wait.)
      pages.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
    }
    for (auto& page : pages) {
      const std::string got = page->read_until("\n\n", 5);
      if (got.find("event: status") != std::string::npos) ++streams_served;
      else if (got.rfind("HTTP/1.1 503", 0) == 0) ++streams_refused;
      else ADD_FAILURE() << "an event stream answered: " << got;
    }
    pages.clear();  // dropped
    EXPECT_TRUE(streams_released()) << "wave " << wave << ": dropped event streams are still held";
  }
  const int streams_left = s.server().event_streams();
  EXPECT_EQ(streams_served, 10 * ViewServer::kMaxEventStreams);
  {
    std::vector<std::unique_ptr<RawClient>> pages;
    for (int k = 0; k < ViewServer::kMaxEventStreams; ++k) {
      pages.push_back(std::make_unique<RawClient>(s.port()));
      pages.back()->send("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
      EXPECT_NE(pages.back()->read_until("\n\n", 5).find("event: status"), std::string::npos) << "stream " << k;
    }
  }

  // Clients that never finish a request, and ones that never start one.
  std::vector<std::unique_ptr<RawClient>> slow, silent;
  for (int k = 0; k < 8; ++k) {
    slow.push_back(std::make_unique<RawClient>(s.port()));
    slow.back()->send("GET /api/status HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ");
  }
  for (int k = 0; k < 4; ++k) silent.push_back(std::make_unique<RawClient>(s.port()));
  const auto slow_since = Clock::now();
  std::vector<double> slow_closed(slow.size()), silent_closed(silent.size());  // [s] after slow_since
  std::vector<std::thread> watchers;
  for (std::size_t k = 0; k < slow.size(); ++k)
    watchers.emplace_back([&, k] { slow_closed[k] = slow[k]->seconds_to_close(30); });
  for (std::size_t k = 0; k < silent.size(); ++k)
    watchers.emplace_back([&, k] { silent_closed[k] = silent[k]->seconds_to_close(30); });

  // A burst: each client asks 5 frames at once, as a page that would not
  // wait; its newest is never superseded, so it gets one frame a burst at least.
  constexpr int kClients = 20, kBursts = 5, kAtOnce = 5;  // 25 requests per client
  std::atomic<bool> burst_over{false};
  std::vector<double> status_ms;
  int threads_peak = 0;
  std::thread poller([&] {
    httplib::Client c = s.client();
    while (!burst_over) {
      const auto t0 = Clock::now();
      const auto r = c.Get("/api/status");
      status_ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
      if (!r || r->status != 200) ADD_FAILURE() << "/api/status failed under load";
      threads_peak = std::max(threads_peak, thread_count());
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  std::mutex counts_mutex;
  std::map<int, int> frames;  // per client
  int superseded = 0, other = 0;
  std::string first_other;
  std::vector<std::thread> clients;
  for (int client = 0; client < kClients; ++client)
    clients.emplace_back([&, client] {
      for (int burst = 0; burst < kBursts; ++burst) {
        std::vector<std::thread> at_once;
        for (int k = 0; k < kAtOnce; ++k)
          at_once.emplace_back([&, client, burst, k] {
            const auto r = s.client().Get("/api/frame?index=" + std::to_string((burst + k) % 3) +
                                          "&width=1000&height=1000&zoom=" + std::to_string(1.0 + 0.1 * (burst * kAtOnce + k)) +
                                          "&client=load-" + std::to_string(client));
            std::lock_guard lock(counts_mutex);
            if (r && r->status == 200) ++frames[client];
            else if (r && r->status == 409 && r->body.find("superseded") != std::string::npos) ++superseded;
            else if (++other == 1) first_other = r ? std::to_string(r->status) + " " + r->body : httplib::to_string(r.error());
          });
        for (std::thread& t : at_once) t.join();
      }
    });
  for (std::thread& t : clients) t.join();
  const double burst_s = std::chrono::duration<double>(Clock::now() - slow_since).count();
  burst_over = true;
  poller.join();

  constexpr int kRequests = kClients * kBursts * kAtOnce;
  int rendered = 0, fewest = kRequests;
  for (int client = 0; client < kClients; ++client) {
    EXPECT_GE(frames[client], kBursts) << "client " << client << " got less than a frame a burst";
    rendered += frames[client];
    fewest = std::min(fewest, frames[client]);
  }
  EXPECT_EQ(other, 0) << "the first: " << first_other;
  EXPECT_EQ(rendered + superseded, kRequests);
  EXPECT_EQ(s.server().renders() - renders_before, rendered);

  // The hanging clients are let go: silent ones after the 2 s keep-alive
  // wait, half-sent requests after the 5 s read timeout (a 400) and that
  // wait again (1 s of slack each) ...
  for (std::thread& t : watchers) t.join();
  for (const double t : silent_closed) EXPECT_LT(t, 3.0) << "a silent client was held";
  for (const double t : slow_closed) EXPECT_LT(t, 8.0) << "a client that never finished its request was held";
  // ... and the threads started for the burst end once idle.
  int threads_after = thread_count();
  for (const auto t0 = Clock::now(); threads_after > threads_before + 1 && Clock::now() - t0 < std::chrono::seconds(10);) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    threads_after = thread_count();
  }
  std::sort(status_ms.begin(), status_ms.end());
  ASSERT_GE(status_ms.size(), 20u) << "the burst took " << burst_s << " s";
  const double p50 = status_ms[status_ms.size() / 2], p99 = status_ms[(99 * status_ms.size() + 99) / 100 - 1];
  std::printf("event streams: %d served, %d refused (at most %d at once), %d left open after they were dropped\n",
              streams_served, streams_refused, ViewServer::kMaxEventStreams, streams_left);
  std::printf("bursts: %d clients x %d requests (%d at once) in %.1f s beside %zu slow and %zu silent clients: %d "
              "rendered, %d superseded; frames per client min %d, mean %.1f\n",
              kClients, kBursts * kAtOnce, kAtOnce, burst_s, slow.size(), silent.size(), rendered, superseded, fewest,
              static_cast<double>(rendered) / kClients);
  std::printf("/api/status during the burst: %zu requests, p50 %.1f ms, p99 %.1f ms, max %.1f ms\n", status_ms.size(),
              p50, p99, status_ms.back());
  const int client_threads = kClients * (1 + kAtOnce) + 1 + static_cast<int>(watchers.size());
  std::printf("threads: %d before, %d at the peak (%d of them this test's clients), %d after; silent clients closed "
              "after %.1f s, slow ones after %.1f s; peak RSS (VmHWM, the test process with its clients) %ld kB\n",
              threads_before, threads_peak, client_threads, threads_after,
              *std::max_element(silent_closed.begin(), silent_closed.end()),
              *std::max_element(slow_closed.begin(), slow_closed.end()), proc_status_kb("VmHWM"));
  EXPECT_LT(p99, 100.0);
  EXPECT_LE(threads_after, threads_before + 1);
  EXPECT_LE(threads_peak, threads_before + client_threads + ViewServer::kMaxHttpThreads);
}

TEST_F(View, SavedStatesHaveNoRunToControl) {
  Served s(*states_, nullptr);
  for (const char* path : {"/api/run", "/api/pause"}) {
    const auto r = s.client().Post(path);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 409);
    EXPECT_NE(r->body.find("no run to start or pause"), std::string::npos);
  }
}

TEST_F(View, MovieIsMadeFromEveryFrameAndOffered) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto none = c.Get("/api/movie/file");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  for (const char* bad : {"/api/movie?width=100", "/api/movie?width=400&fps=0", "/api/movie?index=1&width=400"}) {
    const auto r = c.Post(bad);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << bad;
  }
  const auto started = c.Post("/api/movie?width=400&color=u&panel=1&fps=10");
  ASSERT_TRUE(started);
  ASSERT_EQ(started->status, 202) << started->body;
  std::string status;
  for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(60);) {
    status = c.Get("/api/movie")->body;
    if (json_field(status, "state") != "running") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(json_field(status, "state"), "done") << status;
  EXPECT_EQ(json_field(status, "done"), std::to_string(states_->count()));
  const auto file = c.Get("/api/movie/file");
  ASSERT_TRUE(file);
  ASSERT_EQ(file->status, 200);
  EXPECT_EQ(file->get_header_value("Content-Type"), "video/mp4");
  const fs::path copy = scratch("movie") / "got.mp4";
  std::ofstream(copy, std::ios::binary) << file->body;
  const render::VideoInfo v = render::probe_video(copy.string());
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.frames, static_cast<long>(states_->count()));
  EXPECT_GT(v.width, 400);  // the panel beside the 400 px figure
}

TEST_F(View, EventsStreamTheStatus) {
  Served s(*states_, nullptr);
  std::string got;
  httplib::Client c = s.client();
  c.Get("/api/events", [&](const char* data, std::size_t n) {
    got.append(data, n);
    return got.find("\n\n") == std::string::npos;  // one event is enough
  });
  EXPECT_EQ(got.rfind("event: status\ndata: {", 0), 0u) << got;
  const std::size_t data = got.find("data: ") + 6;
  EXPECT_EQ(json_field(got.substr(data, got.find('\n', data) - data), "frames"), std::to_string(states_->count()));
}

TEST_F(View, AVanishedPageGivesItsEventStreamBack) {
  Served s(*states_, nullptr);
  // More pages than streams, one after another, each leaving after its
  // first event: every one is served, so the ones gone have let go.
  for (int k = 0; k < 2 * ViewServer::kMaxEventStreams; ++k) {
    httplib::Client c = s.client();
    std::string got;
    c.Get("/api/events", [&](const char* data, std::size_t n) {
      got.append(data, n);
      return got.find("\n\n") == std::string::npos;
    });
    EXPECT_EQ(got.rfind("event: status", 0), 0u) << "page " << k << ": " << got;
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
  }
}

TEST_F(View, ABusyPortAndBadStateDirectoriesAreNamed) {
  Served first(*states_, nullptr);
  const int port = first.port();
  ViewServer second(*states_, nullptr, scratch("movies").string());
  try {
    second.bind("127.0.0.1", port);
    ADD_FAILURE() << "a second server bound a busy port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos)
        << e.what();
  }
  const fs::path empty = scratch("empty");
  try {
    StateDirectory none(empty.string());
    ADD_FAILURE() << "an empty directory was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no state files"), std::string::npos) << e.what();
  }
  std::ofstream(empty / "state_00000.bin") << "not a state";
  try {
    StateDirectory corrupt(empty.string());
    ADD_FAILURE() << "a corrupt state was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("state_00000.bin"), std::string::npos) << e.what();
  }
}

TEST_F(View, ADirectoryBeingWrittenIsFollowed) {
  const fs::path dir = scratch("growing");
  const std::vector<std::string> files = state_files(OVALDEM_TINY_STATES);
  ASSERT_GE(files.size(), 3u);
  fs::copy_file(files[0], dir / fs::path(files[0]).filename(), fs::copy_options::overwrite_existing);
  StateDirectory growing(dir.string());
  Served s(growing, nullptr);
  httplib::Client c = s.client();
  EXPECT_EQ(json_field(c.Get("/api/status")->body, "frames"), "1");
  // As a run writes them: a temporary name, then the final one.
  const fs::path temp = dir / (fs::path(files[1]).filename().string() + ".part");
  fs::copy_file(files[1], temp);
  std::ofstream(dir / "notes.txt") << "not a state";
  fs::rename(temp, dir / fs::path(files[1]).filename());
  std::string status = wait_for_status(c, [](const std::string& st) { return json_field(st, "frames") == "2"; }, 10);
  EXPECT_EQ(json_field(status, "frames"), "2");
  const auto r = c.Get("/api/frame?index=1&width=400&height=400");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json_field(r->get_header_value("X-Frame-Info"), "title"), fs::path(files[1]).stem().string());
}

// The tiny case, sheared further so that pausing has time to show.
Case long_tiny_case() {
  Case c = load_case(OVALDEM_TINY_CASE);
  c.shear.final_strain = 0.1;
  c.output.state_every_strain = 0.0;
  return c;
}

TEST(ViewLive, RunPausesResumesAndFinishes) {
  LiveRun run(long_tiny_case(), scratch("live").string(), /*start_paused=*/true);
  Served s(run, &run);
  httplib::Client c = s.client();
  EXPECT_EQ(json_field(c.Get("/api/info")->body, "live"), "true");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::string status = c.Get("/api/status")->body;
  EXPECT_EQ(json_field(status, "state"), "paused");
  EXPECT_EQ(json_field(status, "frames"), "0");  // nothing ran while paused
  const auto early = c.Get("/api/frame?index=0&width=400&height=400");
  ASSERT_TRUE(early);
  EXPECT_EQ(early->status, 400);
  EXPECT_NE(early->body.find("no frames yet"), std::string::npos);

  ASSERT_EQ(c.Post("/api/run")->status, 200);
  // A movie of the preparation so far: falling grains and a descending
  // plate, in frames of one size.
  status = wait_for_status(c, [](const std::string& st) { return std::stoi(json_field(st, "frames")) >= 3; }, 120);
  ASSERT_EQ(json_field(c.Post("/api/pause")->body, "state"), "paused");
  ASSERT_NE(json_field(c.Get("/api/status")->body, "stage"), "shear") << "the preparation was over too soon";
  const std::string prep_frames = json_field(c.Get("/api/status")->body, "frames");
  ASSERT_EQ(c.Post("/api/movie?width=300&color=speed")->status, 202);
  status = wait_for_status(c, [](const std::string& st) { return nlohmann::json::parse(st)["movie"]["state"] != "running"; }, 60);
  const auto movie = c.Get("/api/movie/file");
  ASSERT_TRUE(movie);
  ASSERT_EQ(movie->status, 200) << status;
  const fs::path copy = scratch("live-movie") / "prep.mp4";
  std::ofstream(copy, std::ios::binary) << movie->body;
  EXPECT_EQ(render::probe_video(copy.string()).frames, std::stol(prep_frames));
  ASSERT_EQ(c.Post("/api/run")->status, 200);
  status = wait_for_status(c, [](const std::string& st) { return json_field(st, "stage") == "shear"; }, 120);
  ASSERT_EQ(json_field(status, "stage"), "shear") << status;
  const auto paused = c.Post("/api/pause");
  ASSERT_EQ(paused->status, 200);
  EXPECT_EQ(json_field(paused->body, "state"), "paused");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string frames = json_field(c.Get("/api/status")->body, "frames");
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_EQ(json_field(c.Get("/api/status")->body, "frames"), frames) << "frames came while paused";
  const int n = std::stoi(frames);
  const auto latest = c.Get("/api/frame?index=" + std::to_string(n - 1) + "&width=400&height=400&panel=1&band=1");
  ASSERT_TRUE(latest);
  ASSERT_EQ(latest->status, 200) << latest->body;
  EXPECT_EQ(json_field(latest->get_header_value("X-Frame-Info"), "sheared"), "true");
  const auto first = c.Get("/api/frame?index=0&width=400&height=400");
  EXPECT_EQ(json_field(first->get_header_value("X-Frame-Info"), "sheared"), "false");  // the free fall
  EXPECT_EQ(json_field(first->get_header_value("X-Frame-Info"), "band"), "null");      // no shear zone

  ASSERT_EQ(c.Post("/api/run")->status, 200);
  status = wait_for_status(c, [](const std::string& st) { return json_field(st, "state") == "done"; }, 120);
  ASSERT_EQ(json_field(status, "state"), "done") << status;
  EXPECT_GT(std::stoi(json_field(status, "frames")), n);
  EXPECT_TRUE(fs::exists(scratch("live") / "summary.json"));  // the run's own outputs
}

TEST(ViewLive, AFailedRunSaysWhy) {
  Case c = long_tiny_case();
  c.preparation.max_time = 0.05;  // the free fall cannot settle in this
  LiveRun run(c, scratch("failing").string(), false);
  Served s(run, &run);
  httplib::Client client = s.client();
  const std::string status =
      wait_for_status(client, [](const std::string& st) { return json_field(st, "state") == "failed"; }, 60);
  EXPECT_EQ(json_field(status, "state"), "failed");
  EXPECT_NE(json_field(status, "message").find("did not settle"), std::string::npos) << status;
}

}  // namespace
}  // namespace ovaldem::app
