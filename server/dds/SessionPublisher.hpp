#pragma once
/// The server's side of a session on DDS: what it writes. SessionInfo, AgentFrame (best effort,
/// and reliably for recorders when one listens), ShipState and Event.
#include <chrono>
#include <cstdint>
#include <vector>

#include <velosPubSubTypes.h>

#include "common/crowd/Simulation.hpp"
#include "idl/transport/Participant.hpp"

namespace velos::server {

struct PublishStats {
  std::uint64_t frames{0};           ///< ticks published
  std::uint64_t failed_writes{0};    ///< best-effort or reliable writes that failed (dropped)
  std::uint64_t reliable_frames{0};  ///< ticks written whole on the reliable topic
  std::uint64_t reliable_skipped{0}; ///< ticks not written there while a recorder was behind
};

class SessionPublisher {
 public:
  explicit SessionPublisher(transport::Participant& participant);

  bool publish_session(const SessionInfo& info);
  /// This tick's agents (in chunks) and the ship's state; `stamp_ns` is CLOCK_MONOTONIC now.
  void publish_frame(const crowd::Simulation& sim, std::uint64_t stamp_ns);
  /// The chunks last built by publish_frame, for a recorder.
  [[nodiscard]] const std::vector<AgentFrame>& last_frame() const { return chunks_; }
  /// The ship's state last published with a frame.
  [[nodiscard]] const ShipState& last_ship() const { return ship_state_; }
  void publish_events(std::vector<Event>& events);

  /// Waits until every matched reader has acknowledged the session state, the events and the
  /// reliable frames, or `timeout` passes.
  bool flush(std::chrono::milliseconds timeout);
  /// Waits until the recorders have acknowledged every reliable frame (true if none listens).
  bool flush_frames(std::chrono::milliseconds timeout);
  [[nodiscard]] int frame_subscribers() const { return agents_.matched(); }
  [[nodiscard]] int session_subscribers() const { return session_.matched(); }
  [[nodiscard]] int ship_subscribers() const { return ship_.matched(); }
  [[nodiscard]] int recorders() const { return reliable_agents_.matched(); }
  /// Readers of frames on either topic (a live capture reads the reliable one, as recorders do).
  [[nodiscard]] int frame_readers() const { return frame_subscribers() + recorders(); }
  [[nodiscard]] const PublishStats& stats() const { return stats_; }

 private:
  transport::Writer<SessionInfoPubSubType> session_;
  transport::Writer<AgentFramePubSubType> agents_;
  transport::Writer<AgentFramePubSubType> reliable_agents_;
  transport::Writer<ShipStatePubSubType> ship_;
  transport::Writer<EventPubSubType> events_;
  std::vector<AgentFrame> chunks_;
  ShipState ship_state_;
  PublishStats stats_;
  bool recorder_stalled_{false};
};

}  // namespace velos::server
