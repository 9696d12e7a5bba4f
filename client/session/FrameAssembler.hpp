#pragma once
/// Puts a tick's agent-frame chunks back together. A best-effort subscriber may lose a chunk: then
/// that tick is never whole, and it is counted as missed when a chunk of another tick arrives.
#include <cstdint>
#include <optional>
#include <vector>

#include <velosPubSubTypes.h>

namespace velos::client {

/// Every agent of one tick, in id order.
struct WholeFrame {
  std::uint64_t tick{0};
  double sim_time{0.0};
  std::uint64_t stamp_ns{0};  ///< when the server wrote it (CLOCK_MONOTONIC)
  std::vector<AgentState> agents;
};

class FrameAssembler {
 public:
  /// Adds a chunk. True if it made its tick whole: frame() is then that tick.
  bool add(const AgentFrame& chunk);
  [[nodiscard]] const std::optional<WholeFrame>& frame() const { return frame_; }
  [[nodiscard]] std::uint64_t completed() const { return completed_; }
  /// Ticks of which some chunks came but not all.
  [[nodiscard]] std::uint64_t missed() const { return missed_; }
  /// Chunks that contradicted their tick (sizes, indices) and were dropped.
  [[nodiscard]] std::uint64_t malformed() const { return malformed_; }

 private:
  void start(const AgentFrame& chunk);

  std::optional<WholeFrame> frame_;
  WholeFrame pending_;
  bool pending_open_{false};
  std::uint16_t chunks_{0};
  std::vector<std::uint8_t> received_;
  std::uint16_t received_count_{0};
  std::uint64_t completed_{0}, missed_{0}, malformed_{0};
};

}  // namespace velos::client
