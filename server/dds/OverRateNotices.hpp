#pragma once
/// Inputs refused for their sender's rate are told of in one rejection a second per participant
/// and topic, not one each. A client flooding at 1,000 inputs/s would otherwise make the server
/// publish some 940 rejection events a second to every subscriber and record each one: the load
/// that, in the soak, slowed everyone's discovery until joins failed (docs/soak.md). The first
/// refusal after a quiet second is told at once; the rest of that second in one notice after it,
/// with how many it stands for (the words: idl/transport/RefusedNotice.hpp).
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "server/dds/Rejection.hpp"

namespace velos::server {

class OverRateNotices {
 public:
  using Clock = std::chrono::steady_clock;
  explicit OverRateNotices(double max_rate, Clock::duration every = std::chrono::seconds(1))
      : max_rate_(max_rate), every_(every) {}

  /// One more input of `participant` on `topic` refused for its rate: a rejection now if none was
  /// told for them in the last second, else counted for the next notice.
  void refused(std::uint32_t participant, const std::string& topic, Clock::time_point now, std::vector<Rejection>& out);
  /// The notices whose second has passed with refusals not yet told.
  void due(Clock::time_point now, std::vector<Rejection>& out);
  /// Every refusal not yet told, now (the session ends).
  void flush(std::vector<Rejection>& out);

 private:
  struct Tally {
    Clock::time_point told{};
    std::uint64_t untold{0};
  };
  [[nodiscard]] Rejection notice(std::uint32_t participant, const std::string& topic, std::uint64_t count) const;

  double max_rate_;
  Clock::duration every_;
  std::map<std::pair<std::uint32_t, std::string>, Tally> tallies_;
};

}  // namespace velos::server
