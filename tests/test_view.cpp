// The viewer over HTTP (apps/view): every endpoint with valid and malformed
// requests, served from inside this process. The states are the tiny case's
// (the cli.run_tiny_case fixture); the live run is the same case.

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "apps/case_file.hpp"
#include "apps/view/view_server.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "render/video_encoder.hpp"
#include "solver/state_io.hpp"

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

// A value of a flat JSON object, as text ("" when absent); enough for
// the fields these tests read.
std::string json_field(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto at = json.find(tag);
  if (at == std::string::npos) return "";
  std::size_t begin = at + tag.size(), end = begin;
  if (json[begin] == '"') {
    end = json.find('"', begin + 1);
    return json.substr(begin + 1, end - begin - 1);
  }
  if (json[begin] == '[') return json.substr(begin, json.find(']', begin) - begin + 1);
  while (end < json.size() && json[end] != ',' && json[end] != '}') ++end;
  return json.substr(begin, end - begin);
}

// A server on a free loopback port, serving on its own thread.
class Served {
 public:
  Served(FrameSource& source, LiveRun* live) : server_(source, live, scratch("movies").string()) {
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
  EXPECT_NE(info->body.find("\"key\": \"coordination\""), std::string::npos);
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
  std::sscanf(json_field(a, "window_mm").c_str(), "[%lf, %lf, %lf, %lf]", &u[0], &u[1], &u[2], &u[3]);
  std::sscanf(json_field(b, "window_mm").c_str(), "[%lf, %lf, %lf, %lf]", &w[0], &w[1], &w[2], &w[3]);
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

TEST_F(View, FastRequestsAreCoalescedNotQueued) {
  Served s(*states_, nullptr);
  const long before = s.server().renders();
  constexpr int kRequests = 40;
  std::atomic<int> rendered{0}, superseded{0}, other{0};
  std::vector<std::thread> clients;
  for (int k = 0; k < kRequests; ++k)
    clients.emplace_back([&, k] {
      const auto r = s.client().Get("/api/frame?index=" + std::to_string(k % 3) + "&width=1600&height=1600&zoom=" +
                                    std::to_string(1.0 + 0.05 * k));
      if (r && r->status == 200) ++rendered;
      else if (r && r->status == 409 && r->body.find("superseded") != std::string::npos) ++superseded;
      else ++other;
    });
  for (std::thread& t : clients) t.join();
  std::printf("%d requests: %d rendered, %d superseded\n", kRequests, rendered.load(), superseded.load());
  EXPECT_EQ(other, 0);
  EXPECT_EQ(rendered + superseded, kRequests);
  EXPECT_EQ(s.server().renders() - before, rendered);  // nothing rendered that nobody got
  EXPECT_GT(superseded, 0);
  EXPECT_GE(rendered, 1);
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
  EXPECT_EQ(json_field(got, "frames"), std::to_string(states_->count()));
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
  status = wait_for_status(c, [](const std::string& st) { return st.find("\"state\": \"running\", \"done\"") == std::string::npos; }, 60);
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
  const auto latest = c.Get("/api/frame?index=" + std::to_string(n - 1) + "&width=400&height=400&panel=1");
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
