// The dashboard's connection workers (a cpp-httplib TaskQueue): a thread per connection being
// served, started when none is idle, up to `max_threads`, and ended after `idle_s` without
// work. cpp-httplib's own pool is fixed (8 threads here): 8 open event streams, or 8 clients
// that connect and send nothing, left no thread for /api/fleet. Connections beyond the cap
// wait their turn.
#pragma once

#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace quad::web_detail {

class GrowingPool : public httplib::TaskQueue {
 public:
  GrowingPool(std::size_t max_threads, double idle_s) : max_(max_threads), idle_s_(idle_s) {}
  ~GrowingPool() override { shutdown(); }

  void enqueue(std::function<void()> fn) override {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(fn));
    if (idle_ == 0 && running_ < max_) {
      ++running_;
      std::thread([this] { work(); }).detach();  // shutdown() waits for every one to end
    }
    cv_.notify_one();
  }

  // Lets the queued jobs run, then waits until every thread has ended.
  void shutdown() override {
    std::unique_lock<std::mutex> lock(mutex_);
    stop_ = true;
    cv_.notify_all();
    ended_.wait(lock, [this] { return running_ == 0; });
  }

  std::size_t threads() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return running_;
  }

 private:
  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      ++idle_;
      const bool got = cv_.wait_for(lock, std::chrono::duration<double>(idle_s_),
                                    [this] { return stop_ || !jobs_.empty(); });
      --idle_;
      if (!jobs_.empty()) {
        auto fn = std::move(jobs_.front());
        jobs_.pop_front();
        lock.unlock();
        fn();
        lock.lock();
        continue;
      }
      if (stop_ || !got) break;  // stopping, or idle too long: this thread ends
    }
    --running_;
    ended_.notify_all();
  }

  const std::size_t max_;
  const double idle_s_;
  mutable std::mutex mutex_;
  std::condition_variable cv_, ended_;
  std::deque<std::function<void()>> jobs_;
  std::size_t running_ = 0, idle_ = 0;
  bool stop_ = false;
};

}  // namespace quad::web_detail
