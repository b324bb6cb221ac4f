#pragma once
// A consumer on a worker thread fed through a bounded queue: the producer (rendering) and the
// consumer (encoding) overlap, so that both cores work. Push blocks only while the queue is
// full. An exception thrown by the consumer stops the consumption and is rethrown by the next
// Push or by Close. The destructor closes (and drops unconsumed items after a failure).

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace gyrophase {

template <typename Item>
class FrameQueue {
 public:
  FrameQueue(std::function<void(Item&)> consume, size_t capacity)
      : consume_(std::move(consume)), capacity_(capacity), worker_([this] { Run(); }) {}
  ~FrameQueue() { Stop(); }
  FrameQueue(const FrameQueue&) = delete;
  FrameQueue& operator=(const FrameQueue&) = delete;

  void Push(Item item) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(item));
    lock.unlock();
    changed_.notify_all();
  }

  // Waits until every pushed item is consumed; rethrows a consumer failure.
  void Close() {
    Stop();
    if (error_) std::rethrow_exception(error_);
  }

  // Seconds the consumer spent consuming (valid after Close).
  double BusySeconds() const { return busy_s_; }

 private:
  void Run() {
    for (;;) {
      Item item;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
        if (queue_.empty()) return;
        item = std::move(queue_.front());
        queue_.pop_front();
      }
      changed_.notify_all();
      if (error_) continue;  // only this thread writes error_ before Stop() joins
      try {
        const auto start = std::chrono::steady_clock::now();
        consume_(item);
        busy_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        changed_.notify_all();
      }
    }
  }

  void Stop() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    changed_.notify_all();
    if (worker_.joinable()) worker_.join();
  }

  std::function<void(Item&)> consume_;
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool closing_ = false;
  std::exception_ptr error_;
  double busy_s_ = 0.0;
  std::thread worker_;  // last: starts after everything above is initialised
};

}  // namespace gyrophase
