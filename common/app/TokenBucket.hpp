#pragma once
/// A rate limit: at most `rate` a second on average and `burst` at once. The time is given, not
/// read, so that callers decide which clock (and tests can step it). Header-only.
#include <algorithm>
#include <chrono>

namespace velos::app {

class TokenBucket {
 public:
  using Clock = std::chrono::steady_clock;
  TokenBucket(double rate, double burst, Clock::time_point now) : rate_(rate), burst_(burst), tokens_(burst), at_(now) {}

  /// Takes one token if there is one; false if over the limit.
  bool take(Clock::time_point now) {
    tokens_ = std::min(burst_, tokens_ + rate_ * std::chrono::duration<double>(now - at_).count());
    at_ = now;
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
  }

 private:
  double rate_, burst_, tokens_;
  Clock::time_point at_;
};

}  // namespace velos::app
