// SPDX-License-Identifier: MIT
#pragma once
// What the viewer's tests (test_view_*.cpp) share: a server on a free
// loopback port serving in the test process, a bare TCP client for the
// clients httplib's would not be, JSON fields, and the tiny case's states
// (the cli.run_tiny_case fixture) as the View suite's frame source.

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

#include "analysis/strain_window.hpp"
#include "apps/view/access.hpp"
#include "apps/view/study_view.hpp"
#include "apps/view/view_server.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "render/video_encoder.hpp"
#include "run/case_file.hpp"
#include "solver/state_io.hpp"

// Not in an anonymous namespace: the five files of test_view share one View
// fixture (GoogleTest wants one class per suite).
namespace ovaldem::view {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

inline fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ovaldem-test-view-" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

inline render::PngFile decode(const std::string& bytes, const std::string& name) {
  const fs::path path = scratch("png") / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return render::read_png(path.string());
}

// The figure as `ovaldem render` makes it: here, with a context of our own.
inline render::Figure render_directly(const solver::Snapshot& s, const render::FigureOptions& o) {
  render::GlContext gl;
  render::EllipseRenderer renderer(gl);
  return render::render_figure(renderer, s, o);
}

// The first member named `key` in a JSON document, depth first in the
// document's order, as text: a string's characters, any other value as
// JSON ("" when absent or the text is not JSON).
inline std::string json_field(const std::string& json, const std::string& key) {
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
    start();
  }
  explicit Served(StudyView& study, std::string token = {}) : server_(study, std::move(token)) { start(); }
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
  void start() {
    port_ = server_.bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_.serve(); });
  }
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
  void send(const std::string& text) {
    ASSERT_EQ(::send(fd_, text.data(), text.size(), MSG_NOSIGNAL), static_cast<ssize_t>(text.size()));
  }
  // What arrives until `end` has come, the server closes, or `seconds` pass.
  std::string read_until(const std::string& end, double seconds) {
    std::string got;
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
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

inline int thread_count() {
  const auto tasks = fs::directory_iterator("/proc/self/task");
  return static_cast<int>(std::distance(fs::begin(tasks), fs::end(tasks)));
}

// A line of /proc/self/status in kB ("VmHWM": the peak resident set).
inline long proc_status_kb(const std::string& key) {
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
  static inline StateDirectory* states_ = nullptr;
};

}  // namespace ovaldem::view
