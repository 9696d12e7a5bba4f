#pragma once
/// One browser's place in the session: a DDS participant of its own (so the server tells people
/// apart, and checks each one's inputs, as it does for every velos-client) that joins with the
/// name and role of the browser's invite and writes its inputs.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <velos.h>

#include "client/session/SessionInputs.hpp"
#include "idl/transport/Participant.hpp"
#include "server/gateway/BrowserCommand.hpp"
#include "server/gateway/Invites.hpp"

namespace velos::gateway {

class BrowserSeat {
 public:
  using Clock = std::chrono::steady_clock;
  /// Creates the participant and writes the join. Throws std::runtime_error if DDS cannot.
  BrowserSeat(const transport::ParticipantOptions& session, const Invite& who);
  /// Leaves the session (the server removes the avatar).
  ~BrowserSeat();
  BrowserSeat(const BrowserSeat&) = delete;
  BrowserSeat& operator=(const BrowserSeat&) = delete;

  /// What changed for this person in the newest session info and events.
  enum class Change { None, Joined, Failed };
  Change update(const SessionInfo& info, Clock::time_point now);
  /// The server rejected this client's join (an EVENT_REJECTED naming its key).
  void rejected(const std::string& why) {
    if (!joined() && failure_.empty()) failure_ = why;
  }
  [[nodiscard]] const std::string& failure() const { return failure_; }
  [[nodiscard]] bool is_mine(const Event& e) const {
    return e.client() == inputs_.key() || (joined() && e.participant() == inputs_.participant_id());
  }

  /// Writes `command` as this person's input, or keeps it (at most kMaxWaiting) until the server's
  /// input readers have matched this participant's writers. Empty if written or kept, else why not.
  std::string send(const BrowserCommand& command);
  static constexpr std::size_t kMaxWaiting = 64;
  void heartbeat(std::uint64_t last_tick) { inputs_.heartbeat(last_tick); }

 private:
  bool write(const BrowserCommand& command);

 public:

  [[nodiscard]] bool joined() const { return inputs_.participant_id() != 0; }
  [[nodiscard]] std::uint32_t participant() const { return inputs_.participant_id(); }
  [[nodiscard]] std::int32_t avatar() const { return inputs_.avatar(); }
  [[nodiscard]] const Invite& who() const { return who_; }

 private:
  Invite who_;
  std::unique_ptr<transport::Participant> participant_;
  client::SessionInputs inputs_;  // after the participant: its writers go first
  Clock::time_point deadline_;
  std::vector<BrowserCommand> waiting_;  // until the server's readers have matched
  std::string failure_;
  bool reported_{false};
};

}  // namespace velos::gateway
