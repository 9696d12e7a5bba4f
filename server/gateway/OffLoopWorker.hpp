#pragma once
/// What the gateway's one io thread (every browser's frames) must not wait for, done on a thread of
/// its own in the order asked: making a browser's seat (a DDS participant takes up to some 400 ms),
/// ending one (its leave waits up to 2 s for the server's acknowledgement), and the populations of
/// a new seed (a run's start, made again).
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "server/gateway/BrowserSeat.hpp"

namespace velos::gateway {

class OffLoopWorker {
 public:
  OffLoopWorker() : worker_([this] { work(); }) {}
  /// Runs every job given so far, then stops.
  ~OffLoopWorker() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
  }
  OffLoopWorker(const OffLoopWorker&) = delete;
  OffLoopWorker& operator=(const OffLoopWorker&) = delete;

  /// Runs `job` on the worker thread, after the jobs before it.
  void run(std::function<void()> job) {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    wake_.notify_one();
  }
  /// Ends `seat` (its leave) here, once the caller has let go of it.
  void retire(std::shared_ptr<BrowserSeat> seat) {
    run([s = std::move(seat)]() mutable { s.reset(); });
  }

 private:
  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
      while (!jobs_.empty()) {
        auto job = std::move(jobs_.front());
        jobs_.pop_front();
        lock.unlock();
        job();
        lock.lock();
      }
      if (stop_) return;
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stop_{false};
  std::thread worker_;  // last: starts once the rest is made
};

}  // namespace velos::gateway
