#pragma once
/// What a program links to take part in a session: join with a role, read the session's state,
/// move its avatar, act as crew, run the session as a designer. Heartbeats go out by themselves
/// on every poll, so the server keeps the participant while the program polls.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <velosPubSubTypes.h>

#include "client/session/SessionView.hpp"
#include "idl/transport/Participant.hpp"

namespace velos::client {

/// "observer", "designer", "crew" or "passenger" (transport::role_name); false if none.
bool parse_role(const std::string& name, Role& out);

class SessionClient {
 public:
  explicit SessionClient(transport::Participant& participant, ViewOptions view = {});

  /// Joins as `name` with `role` and waits until the server lists this client among its
  /// participants. False on timeout, or if the server rejected the join (see failure()).
  bool join(const std::string& name, Role role, std::chrono::milliseconds timeout);
  /// Leaves the session (the server removes the avatar).
  void leave();

  // Inputs; each returns false if it could not be written. The server may still reject it: an
  // EVENT_REJECTED addressed to this participant says why.
  bool move(double vx, double vy);
  bool go_to(double x, double y);
  bool crew(CrewActionKind kind, const std::string& name = {}, double x0 = 0, double y0 = 0, double x1 = 0,
            double y1 = 0, std::int32_t deck = -1);
  bool control(ControlKind kind, std::uint64_t count = 0, double a = 0, double b = 0);
  /// Sends an avatar input as given (no check): for tests of the server's validation.
  bool send(AvatarInput input);

  /// Polls the view, and sends a heartbeat when one is due.
  bool poll();
  bool wait_and_poll(std::chrono::milliseconds timeout);

  [[nodiscard]] SessionView& view() { return view_; }
  [[nodiscard]] const SessionView& view() const { return view_; }
  [[nodiscard]] const std::string& client_key() const { return key_; }
  [[nodiscard]] std::uint32_t participant_id() const { return id_; }
  [[nodiscard]] std::int32_t avatar() const { return avatar_; }
  [[nodiscard]] bool joined() const { return id_ != 0; }
  /// Why the last join failed.
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// Rejections of this participant's inputs seen so far.
  [[nodiscard]] std::uint64_t rejections() const { return rejections_; }
  [[nodiscard]] const std::string& last_rejection() const { return last_rejection_; }

 private:
  void heartbeat();
  void watch(const Event& e);
  bool avatar_input(AvatarMode mode, double x, double y);
  void refresh_identity();

  SessionView view_;
  transport::Writer<JoinPubSubType> join_;
  transport::Writer<LeavePubSubType> leave_;
  transport::Writer<HeartbeatPubSubType> heartbeat_;
  transport::Writer<AvatarInputPubSubType> avatar_writer_;
  transport::Writer<CrewActionPubSubType> crew_;
  transport::Writer<SessionControlPubSubType> control_;
  std::string key_;
  std::uint32_t id_{0};
  std::int32_t avatar_{-1};
  std::uint64_t seq_{0};
  std::chrono::steady_clock::time_point next_heartbeat_{};
  std::string failure_;
  std::uint64_t rejections_{0};
  std::string last_rejection_;
};

}  // namespace velos::client
