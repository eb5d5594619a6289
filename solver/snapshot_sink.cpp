// SPDX-License-Identifier: MIT
#include "solver/snapshot_sink.hpp"

#include <stdexcept>

namespace ovaldem::solver {

AsyncSink::AsyncSink(std::unique_ptr<SnapshotSink> inner, std::size_t capacity)
    : inner_(std::move(inner)), capacity_(capacity) {
  if (capacity_ == 0) throw std::invalid_argument("AsyncSink needs a capacity of at least 1");
  worker_ = std::thread([this] { work(); });
}

AsyncSink::~AsyncSink() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!closed_) {
      abandoned_ = closing_ = closed_ = true;
      queue_.clear();
      changed_.notify_all();
    }
  }
  if (worker_.joinable()) worker_.join();
}

void AsyncSink::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);  // sticky: every later call fails too
}

void AsyncSink::consume(const Snapshot& snapshot) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < capacity_ || error_ != nullptr; });
  rethrow_locked();
  if (closing_) throw std::logic_error("AsyncSink: consume after close");
  queue_.push_back(snapshot);
  changed_.notify_all();
}

void AsyncSink::work() {
  for (;;) {
    Snapshot next;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) break;  // closing, and drained (or abandoned)
      next = std::move(queue_.front());
    }
    try {
      inner_->consume(next);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    // Popped after use: the queue bounds what is in flight (an abandoning
    // destructor may have emptied it meanwhile).
    if (!queue_.empty()) queue_.pop_front();
    changed_.notify_all();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (abandoned_) return;
  }
  try {
    inner_->close();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::current_exception();
  }
}

void AsyncSink::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closing_ = true;
    closed_ = true;
    changed_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  rethrow_locked();
}

}  // namespace ovaldem::solver
