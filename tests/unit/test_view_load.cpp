// SPDX-License-Identifier: MIT
// The viewer under load (apps/view): coalesced and bounded requests, many
// clients, slow and vanished ones, the event stream.

#include "view_fixture.hpp"

namespace ovaldem::view {
namespace {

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
        const auto r = s.client().Get("/api/frame?index=" + std::to_string(k % 3) +
                                      "&width=1600&height=1600&zoom=" + std::to_string(1.0 + 0.05 * k) + client);
        if (r && r->status == 200)
          ++rendered;
        else if (r && r->status == 409 && r->body.find("superseded") != std::string::npos)
          ++superseded;
        else
          ++other;
      });
    for (std::thread& t : clients) t.join();
    std::printf("%d requests%s: %d rendered, %d superseded\n", requests,
                client.empty() ? " without an id" : " of one page", rendered.load(), superseded.load());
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
  figure.kind = FrameRequest::Kind::kFigure;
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
  EXPECT_EQ(b2.wait_for(std::chrono::seconds(0)), std::future_status::ready)
      << "c was rendered before b, who came first";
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
      if (got.find("event: status") != std::string::npos)
        ++streams_served;
      else if (got.rfind("HTTP/1.1 503", 0) == 0)
        ++streams_refused;
      else
        ADD_FAILURE() << "an event stream answered: " << got;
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
            const auto r =
                s.client().Get("/api/frame?index=" + std::to_string((burst + k) % 3) +
                               "&width=1000&height=1000&zoom=" + std::to_string(1.0 + 0.1 * (burst * kAtOnce + k)) +
                               "&client=load-" + std::to_string(client));
            std::lock_guard lock(counts_mutex);
            if (r && r->status == 200)
              ++frames[client];
            else if (r && r->status == 409 && r->body.find("superseded") != std::string::npos)
              ++superseded;
            else if (++other == 1)
              first_other = r ? std::to_string(r->status) + " " + r->body : httplib::to_string(r.error());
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

  // The hanging clients are let go (they wait in reception, on no thread):
  // silent ones after the 2 s wait for a first byte, half-sent requests at
  // the 5 s header deadline (a 408), 1 s of slack each ...
  for (std::thread& t : watchers) t.join();
  for (const double t : silent_closed) EXPECT_LT(t, 3.0) << "a silent client was held";
  for (const double t : slow_closed) EXPECT_LT(t, 8.0) << "a client that never finished its request was held";
  // ... and the threads started for the burst end once idle.
  int threads_after = thread_count();
  for (const auto t0 = Clock::now();
       threads_after > threads_before + 1 && Clock::now() - t0 < std::chrono::seconds(10);) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    threads_after = thread_count();
  }
  std::sort(status_ms.begin(), status_ms.end());
  ASSERT_GE(status_ms.size(), 20u) << "the burst took " << burst_s << " s";
  const double p50 = status_ms[status_ms.size() / 2], p99 = status_ms[(99 * status_ms.size() + 99) / 100 - 1];
  std::printf("event streams: %d served, %d refused (at most %d at once), %d left open after they were dropped\n",
              streams_served, streams_refused, ViewServer::kMaxEventStreams, streams_left);
  std::printf(
      "bursts: %d clients x %d requests (%d at once) in %.1f s beside %zu slow and %zu silent clients: %d "
      "rendered, %d superseded; frames per client min %d, mean %.1f\n",
      kClients, kBursts * kAtOnce, kAtOnce, burst_s, slow.size(), silent.size(), rendered, superseded, fewest,
      static_cast<double>(rendered) / kClients);
  std::printf("/api/status during the burst: %zu requests, p50 %.1f ms, p99 %.1f ms, max %.1f ms\n", status_ms.size(),
              p50, p99, status_ms.back());
  const int client_threads = kClients * (1 + kAtOnce) + 1 + static_cast<int>(watchers.size());
  std::printf(
      "threads: %d before, %d at the peak (%d of them this test's clients), %d after; silent clients closed "
      "after %.1f s, slow ones after %.1f s; peak RSS (VmHWM, the test process with its clients) %ld kB\n",
      threads_before, threads_peak, client_threads, threads_after,
      *std::max_element(silent_closed.begin(), silent_closed.end()),
      *std::max_element(slow_closed.begin(), slow_closed.end()), proc_status_kb("VmHWM"));
  EXPECT_LT(p99, 100.0);
  EXPECT_LE(threads_after, threads_before + 1);
  EXPECT_LE(threads_peak, threads_before + client_threads + ViewServer::kMaxHttpThreads);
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

}  // namespace
}  // namespace ovaldem::view
