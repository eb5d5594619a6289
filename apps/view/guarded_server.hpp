// SPDX-License-Identifier: MIT
#pragma once
// The viewer's HTTP server (cpp-httplib) made safe from slow and idle
// clients. httplib serves each connection on a pool thread for as long as
// it lasts, its read timeout counting per read: a client that sends a byte
// every second never times out, and 150 of them took every thread (the
// pool's cap is 128) so that no one else was answered.
//
// Here no thread waits on a client. Accepted connections are admitted on
// the accepting thread, and one reception thread poll()s every
// connection that has not yet sent a whole request header (new ones, and
// kept-alive ones between requests); a connection reaches a pool thread
// only once its header is in, and goes back to reception after each
// answer. Bounds:
//   - a first byte within the keep-alive timeout of the connection's
//     arrival (or of its previous answer), and the whole request header
//     within kRequestSeconds of it, else it is closed (with a 408 when part
//     of a request came);
//   - a header of at most kMaxHeaderBytes (431 beyond);
//   - an answer's body (a finished PNG) sent within kWriteSeconds, so that
//     a slow reader releases its thread and its PNG's memory;
//   - at most kMaxPerAddress connections from one address off loopback
//     (loopback is this machine, or an SSH tunnel's end), and at most
//     kMaxConnections waiting in reception.

#include <httplib.h>

#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace ovaldem::view {

class GuardedServer final : public httplib::Server {
 public:
  static constexpr int kRequestSeconds = 5;
  static constexpr int kWriteSeconds = 30;
  static constexpr std::size_t kMaxHeaderBytes = 16384;  // above httplib's 8192 for a URI (414)
  static constexpr int kMaxPerAddress = 32;
  static constexpr std::size_t kMaxConnections = 1024;

  explicit GuardedServer(std::size_t max_threads);
  ~GuardedServer() override;

  // Stops reception (closing what waits there), then the server.
  void stop_serving();
  // Connections now waiting in reception, and open in all (tests).
  std::size_t waiting() const;
  std::size_t open() const;

 private:
  struct Waiting {
    socket_t sock;
    std::string address;                          // the peer's, for the per-address count
    std::string received;                         // what has come of its next request
    std::chrono::steady_clock::time_point since;  // its arrival, or its previous answer
    std::size_t served = 0;                       // requests answered on it (keep-alive)
  };

  // httplib calls it for every accepted connection, on its accepting
  // thread (AdmitInline): into reception, or refused.
  bool process_and_close_socket(socket_t sock) override;
  void receive();         // the reception thread
  void admit(Waiting w);  // into reception (woken)
  void serve(Waiting w);  // one request, on a pool thread
  void close(const Waiting& w);
  bool header_complete(const Waiting& w) const;
  std::chrono::steady_clock::time_point deadline(const Waiting& w) const;

  std::unique_ptr<httplib::TaskQueue> pool_;  // the threads that answer requests
  mutable std::mutex mutex_;
  std::vector<Waiting> waiting_;
  std::map<std::string, int> per_address_;
  std::size_t open_ = 0;
  int wake_[2] = {-1, -1};  // a pipe that wakes reception's poll()
  std::atomic<bool> stopping_{false};
  std::thread reception_;
};

}  // namespace ovaldem::view
