#pragma once
/// Puts a tick's agent-frame chunks back together. A best-effort subscriber may lose a chunk: then
/// that tick is never whole, and it is counted as missed once a newer tick is whole. A reliable
/// subscriber that fell behind gets its backlog chunk key by chunk key, not tick by tick: several
/// ticks are assembled at once, and they still come out whole in tick order.
#include <cstdint>
#include <map>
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
  /// Ticks assembled at once; beyond, the oldest is given up (missed).
  static constexpr std::size_t kMaxPending = 64;

  /// Adds a chunk. True if it made its tick whole: frame() is then that tick.
  bool add(const AgentFrame& chunk);
  [[nodiscard]] const std::optional<WholeFrame>& frame() const { return frame_; }
  [[nodiscard]] std::uint64_t completed() const { return completed_; }
  /// Ticks of which some chunks came but not all.
  [[nodiscard]] std::uint64_t missed() const { return missed_; }
  /// Chunks that contradicted their tick (sizes, indices) and were dropped.
  [[nodiscard]] std::uint64_t malformed() const { return malformed_; }

 private:
  struct Pending {
    WholeFrame frame;
    std::uint16_t chunks{0};
    std::vector<std::uint8_t> received;
    std::uint16_t received_count{0};
  };

  std::optional<WholeFrame> frame_;
  std::map<std::uint64_t, Pending> pending_;  // by tick
  std::uint64_t completed_{0}, missed_{0}, malformed_{0};
};

}  // namespace velos::client
