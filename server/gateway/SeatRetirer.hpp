#pragma once
/// Ends the seats of browsers that have gone on a thread of its own: a seat's leave waits (up to
/// 2 s) for the server to acknowledge it, which the gateway's one io thread must not.
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "server/gateway/BrowserSeat.hpp"

namespace velos::gateway {

class SeatRetirer {
 public:
  SeatRetirer() : worker_([this] { work(); }) {}
  /// Ends every seat given so far, then stops.
  ~SeatRetirer() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
  }
  void retire(std::unique_ptr<BrowserSeat> seat) {
    {
      std::lock_guard lock(mutex_);
      seats_.push_back(std::move(seat));
    }
    wake_.notify_one();
  }

 private:
  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || !seats_.empty(); });
      while (!seats_.empty()) {
        auto seat = std::move(seats_.front());
        seats_.pop_front();
        lock.unlock();
        seat.reset();
        lock.lock();
      }
      if (stop_) return;
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::unique_ptr<BrowserSeat>> seats_;
  bool stop_{false};
  std::thread worker_;  // last: starts once the rest is made
};

}  // namespace velos::gateway
