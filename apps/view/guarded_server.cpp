// SPDX-License-Identifier: MIT
// The viewer's HTTP server, safe from slow and idle clients
// (apps/view/guarded_server.hpp).

#include "apps/view/guarded_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <functional>
#include <list>
#include <stdexcept>
#include <system_error>

namespace ovaldem::view {

namespace {

using Clock = std::chrono::steady_clock;

int millis_until(Clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(ms, 0, 60000));
}

bool wait_for(socket_t sock, short events, Clock::time_point deadline) {
  pollfd p{sock, events, 0};
  for (;;) {
    const int n = ::poll(&p, 1, millis_until(deadline));
    if (n > 0) return true;
    if (n == 0 || errno != EINTR) return false;
  }
}

// "a.b.c.d" or an IPv6 address ("" when the peer is gone).
std::string address_of(const sockaddr_storage& a) {
  char text[INET6_ADDRSTRLEN] = "";
  if (a.ss_family == AF_INET)
    ::inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in&>(a).sin_addr, text, sizeof text);
  else if (a.ss_family == AF_INET6)
    ::inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6&>(a).sin6_addr, text, sizeof text);
  return text;
}

int port_of(const sockaddr_storage& a) {
  if (a.ss_family == AF_INET) return ntohs(reinterpret_cast<const sockaddr_in&>(a).sin_port);
  if (a.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6&>(a).sin6_port);
  return 0;
}

bool loopback_address(const std::string& a) {
  return a.rfind("127.", 0) == 0 || a == "::1" || a.rfind("::ffff:127.", 0) == 0;
}

// One request's stream: the header bytes reception took in, then the
// socket, read until a deadline (the body's) and written within
// kWriteSeconds per write (a whole PNG is one write).
class GuardedStream final : public httplib::Stream {
 public:
  GuardedStream(socket_t sock, std::string received, Clock::time_point read_deadline)
      : sock_(sock), buffer_(std::move(received)), read_deadline_(read_deadline) {}

  bool is_readable() const override { return pos_ < buffer_.size() || wait_for(sock_, POLLIN, read_deadline_); }
  // Writable, and not closed by the client (an event stream notices a page
  // that left by this, as httplib's own stream does).
  bool is_writable() const override {
    if (!wait_for(sock_, POLLOUT, Clock::now() + std::chrono::seconds(GuardedServer::kRequestSeconds))) return false;
    pollfd p{sock_, POLLIN | POLLRDHUP, 0};
    if (::poll(&p, 1, 0) <= 0) return true;
    if (p.revents & (POLLRDHUP | POLLHUP | POLLERR)) return false;
    char byte;
    return ::recv(sock_, &byte, 1, MSG_PEEK | MSG_DONTWAIT) != 0;
  }

  ssize_t read(char* ptr, size_t size) override {
    if (pos_ < buffer_.size()) {
      const std::size_t n = std::min(size, buffer_.size() - pos_);
      std::memcpy(ptr, buffer_.data() + pos_, n);
      pos_ += n;
      return static_cast<ssize_t>(n);
    }
    while (wait_for(sock_, POLLIN, read_deadline_)) {
      const ssize_t n = ::recv(sock_, ptr, size, MSG_DONTWAIT);
      if (n >= 0 || (errno != EAGAIN && errno != EINTR)) return n;
    }
    return -1;
  }

  ssize_t write(const char* ptr, size_t size) override {
    const Clock::time_point deadline = Clock::now() + std::chrono::seconds(GuardedServer::kWriteSeconds);
    std::size_t sent = 0;
    while (sent < size) {
      if (!wait_for(sock_, POLLOUT, deadline)) return -1;  // a reader too slow: let go of the answer
      const ssize_t n = ::send(sock_, ptr + sent, size - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0 && errno != EAGAIN && errno != EINTR) return -1;
      if (n > 0) sent += static_cast<std::size_t>(n);
    }
    return static_cast<ssize_t>(size);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { name(::getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { name(::getsockname, ip, port); }
  socket_t socket() const override { return sock_; }

 private:
  // The address and port getpeername or getsockname gives.
  void name(int (*get)(int, sockaddr*, socklen_t*), std::string& ip, int& port) const {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (get(sock_, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
      ip = address_of(a);
      port = port_of(a);
    }
  }

  socket_t sock_;
  std::string buffer_;
  std::size_t pos_ = 0;
  Clock::time_point read_deadline_;
};

// httplib's task queue, with threads started on demand (up to a cap) and
// ended when idle for a few seconds, so that a burst leaves none behind.
class ElasticPool final : public httplib::TaskQueue {
 public:
  explicit ElasticPool(std::size_t max_threads) : max_threads_(max_threads) {}
  ~ElasticPool() override { shutdown(); }

  void enqueue(std::function<void()> job) override {
    std::lock_guard lock(mutex_);
    reap();
    jobs_.push_back(std::move(job));
    if (jobs_.size() > idle_ && workers_.size() < max_threads_) {
      try {
        Worker& w = workers_.emplace_back();
        w.thread = std::thread([this, &w] { work(w); });
      } catch (const std::system_error&) {
        workers_.pop_back();  // out of threads: a running one takes the job when free
      }
    }
    wake_.notify_one();
  }

  void shutdown() override {
    std::list<Worker> all;
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
      all.swap(workers_);
    }
    wake_.notify_all();
    for (Worker& w : all) w.thread.join();
  }

 private:
  struct Worker {
    std::thread thread;
    bool ended = false;
  };
  static constexpr auto kLinger = std::chrono::seconds(3);

  void work(Worker& self) {
    std::unique_lock lock(mutex_);
    for (;;) {
      ++idle_;
      const bool woken = wake_.wait_for(lock, kLinger, [&] { return stopping_ || !jobs_.empty(); });
      --idle_;
      if (!woken || jobs_.empty()) break;  // idle too long, or stopping with nothing left
      std::function<void()> job = std::move(jobs_.front());
      jobs_.pop_front();
      lock.unlock();
      job();
      lock.lock();
    }
    self.ended = true;  // the next enqueue() joins it
  }

  // Joins the threads that ended (they hold no lock, so this does not wait on them).
  void reap() {
    for (auto w = workers_.begin(); w != workers_.end();)
      if (w->ended) {
        w->thread.join();
        w = workers_.erase(w);
      } else {
        ++w;
      }
  }

  const std::size_t max_threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::list<std::function<void()>> jobs_;
  std::list<Worker> workers_;
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

// httplib's queue for accepted connections: each is admitted to reception
// at once, on the accepting thread (a lock and a pipe write), so that a
// burst of connections starts no threads.
class AdmitInline final : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> admit) override { admit(); }
  void shutdown() override {}
};

// A last word to a client that is being let go, if its socket takes it now.
void say(socket_t sock, const char* status) {
  const std::string text = std::string("HTTP/1.1 ") + status + "\r\nConnection: close\r\nContent-Length: 0\r\n\r\n";
  [[maybe_unused]] const ssize_t n = ::send(sock, text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
}

}  // namespace

GuardedServer::GuardedServer(std::size_t max_threads) : pool_(std::make_unique<ElasticPool>(max_threads)) {
  if (::pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  new_task_queue = [] { return new AdmitInline; };
  reception_ = std::thread([this] { receive(); });
}

GuardedServer::~GuardedServer() {
  stop_serving();
  ::close(wake_[0]);
  ::close(wake_[1]);
}

void GuardedServer::stop_serving() {
  if (!stopping_.exchange(true)) {
    [[maybe_unused]] const ssize_t n = ::write(wake_[1], "x", 1);
  }
  if (reception_.joinable()) reception_.join();
  std::vector<Waiting> left;
  {
    std::lock_guard lock(mutex_);
    left.swap(waiting_);
  }
  for (const Waiting& w : left) close(w);
  stop();
  pool_->shutdown();  // the requests being answered end (and close: stopping)
}

std::size_t GuardedServer::waiting() const {
  std::lock_guard lock(mutex_);
  return waiting_.size();
}

std::size_t GuardedServer::open() const {
  std::lock_guard lock(mutex_);
  return open_;
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  sockaddr_storage peer{};
  socklen_t len = sizeof peer;
  const std::string address =
      ::getpeername(sock, reinterpret_cast<sockaddr*>(&peer), &len) == 0 ? address_of(peer) : "";
  {
    std::lock_guard lock(mutex_);
    const bool crowded =
        waiting_.size() >= kMaxConnections || (!loopback_address(address) && per_address_[address] >= kMaxPerAddress);
    if (crowded || stopping_) {
      if (per_address_[address] == 0) per_address_.erase(address);
      say(sock, "503 Service Unavailable");
      ::shutdown(sock, SHUT_RDWR);
      ::close(sock);
      return true;
    }
    ++per_address_[address];
    ++open_;
  }
  admit({sock, address, "", Clock::now()});
  return true;
}

void GuardedServer::admit(Waiting w) {
  if (stopping_) {
    close(w);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    waiting_.push_back(std::move(w));
  }
  [[maybe_unused]] const ssize_t n = ::write(wake_[1], "x", 1);
}

void GuardedServer::close(const Waiting& w) {
  ::shutdown(w.sock, SHUT_RDWR);
  ::close(w.sock);
  std::lock_guard lock(mutex_);
  if (--per_address_[w.address] <= 0) per_address_.erase(w.address);
  --open_;
}

Clock::time_point GuardedServer::deadline(const Waiting& w) const {
  return w.since + std::chrono::seconds(w.received.empty() ? keep_alive_timeout_sec_ : kRequestSeconds);
}

bool GuardedServer::header_complete(const Waiting& w) const {
  return w.received.find("\r\n\r\n") != std::string::npos || w.received.find("\n\n") != std::string::npos;
}

// Polls every waiting connection; takes in what each sends, hands on those
// whose header is complete, lets go of those past their deadline, too long
// or closed.
void GuardedServer::receive() {
  std::vector<pollfd> fds;
  while (!stopping_) {
    Clock::time_point next = Clock::now() + std::chrono::seconds(1);
    fds.assign(1, pollfd{wake_[0], POLLIN, 0});
    {
      std::lock_guard lock(mutex_);
      for (const Waiting& w : waiting_) {
        fds.push_back({w.sock, POLLIN, 0});
        next = std::min(next, deadline(w));
      }
    }
    if (::poll(fds.data(), fds.size(), millis_until(next) + 1) < 0 && errno != EINTR)
      throw std::system_error(errno, std::generic_category(), "poll");
    char drain[64];
    while (::read(wake_[0], drain, sizeof drain) > 0) {
    }
    std::vector<Waiting> ready, gone;
    {
      std::lock_guard lock(mutex_);
      const Clock::time_point now = Clock::now();
      for (std::size_t k = 1; k < fds.size(); ++k) {
        auto w = std::find_if(waiting_.begin(), waiting_.end(), [&](const Waiting& x) { return x.sock == fds[k].fd; });
        if (w == waiting_.end()) continue;
        bool keep = true;
        if (fds[k].revents != 0) {
          char chunk[2048];
          const std::size_t room =
              std::min(sizeof chunk, kMaxHeaderBytes - std::min(kMaxHeaderBytes, w->received.size()));
          const ssize_t n = room == 0 ? 0 : ::recv(w->sock, chunk, room, MSG_DONTWAIT);
          if (n > 0) w->received.append(chunk, static_cast<std::size_t>(n));
          if (header_complete(*w)) {
            ready.push_back(std::move(*w));
            keep = false;
          } else if (w->received.size() >= kMaxHeaderBytes) {
            say(w->sock, "431 Request Header Fields Too Large");
            keep = false;
            gone.push_back(std::move(*w));
          } else if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
            keep = false;  // closed by the client
            gone.push_back(std::move(*w));
          }
        }
        if (keep && now >= deadline(*w)) {
          if (!w->received.empty()) say(w->sock, "408 Request Timeout");
          keep = false;
          gone.push_back(std::move(*w));
        }
        if (!keep) waiting_.erase(w);
      }
    }
    for (const Waiting& w : gone) close(w);
    for (Waiting& w : ready) pool_->enqueue([this, w]() { serve(w); });
  }
}

// One request on a pool thread; the connection goes back to reception
// after the answer, or is closed. (A request pipelined behind this one is
// not kept: browsers do not pipeline.)
void GuardedServer::serve(Waiting w) {
  GuardedStream stream(w.sock, std::move(w.received), Clock::now() + std::chrono::seconds(kRequestSeconds));
  w.received.clear();
  ++w.served;
  const bool last = stopping_ || w.served >= keep_alive_max_count_;
  bool closed = false;
  const bool ok = process_request(stream, last, closed, [](httplib::Request&) {});
  if (!ok || closed || last) {
    close(w);
    return;
  }
  w.since = Clock::now();
  admit(std::move(w));
}

}  // namespace ovaldem::view
