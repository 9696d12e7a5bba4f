#pragma once
/// A client's view of a running session: the newest SessionInfo, the newest whole AgentFrame,
/// the ship's states and the events, as they arrive.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>

#include <velosPubSubTypes.h>

#include "client/session/FrameAssembler.hpp"
#include "idl/transport/Participant.hpp"

namespace velos::client {

struct ViewOptions {
  bool reliable_frames{false};  ///< read velos/agents/reliable (every tick, for recorders) instead of velos/agents
  /// Ship states kept between polls (best effort: a reader that polls seldom keeps the newest this many).
  int ship_history{1};
};

class SessionView {
 public:
  explicit SessionView(transport::Participant& participant, ViewOptions options = {});

  /// Takes everything that has arrived; true if anything new did.
  bool poll();
  /// Blocks until something arrives or `timeout` passes, then polls.
  bool wait_and_poll(std::chrono::milliseconds timeout);

  [[nodiscard]] const std::optional<SessionInfo>& session() const { return session_; }
  [[nodiscard]] const std::optional<WholeFrame>& frame() const { return frames_.frame(); }
  [[nodiscard]] const FrameAssembler& frames() const { return frames_; }
  /// Whole frames received.
  [[nodiscard]] std::uint64_t frames_received() const { return frames_.completed(); }
  [[nodiscard]] std::uint64_t events_received() const { return events_; }
  [[nodiscard]] bool finished() const {
    return session_ && session_->status() == SessionStatus::SESSION_FINISHED;
  }
  /// Writers matched on the session topic (a server is there).
  [[nodiscard]] int servers() const { return session_reader_.matched(); }
  /// Writers matched on the agent-frame topic. Discovery is not symmetric: a best-effort frame
  /// sent before this side has matched its writer is dropped.
  [[nodiscard]] int frame_publishers() const { return frame_reader_.matched(); }

  /// Called for every whole frame, in order of arrival.
  std::function<void(const WholeFrame&)> on_frame;
  /// Called for every event.
  std::function<void(const Event&)> on_event;
  /// Called for every ship state received (best effort: a slow reader keeps the newest
  /// ViewOptions::ship_history).
  std::function<void(const ShipState&)> on_ship;

 private:
  transport::Reader<SessionInfoPubSubType> session_reader_;
  transport::Reader<AgentFramePubSubType> frame_reader_;
  transport::Reader<EventPubSubType> event_reader_;
  transport::Reader<ShipStatePubSubType> ship_reader_;
  std::optional<SessionInfo> session_;
  FrameAssembler frames_;
  AgentFrame scratch_;
  std::uint64_t events_{0};
};

}  // namespace velos::client
