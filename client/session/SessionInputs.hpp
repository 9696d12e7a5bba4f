#pragma once
/// The inputs a session participant writes: its join and leave, its heartbeats, its avatar's
/// moves, crew actions and session control. Who it is (participant id, avatar) is learnt from the
/// session's own list by whoever reads the session (SessionClient, or the gateway for a browser).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include <velosPubSubTypes.h>

#include "idl/transport/Participant.hpp"

namespace velos::client {

/// A key for a client, unique on this host and across hosts (host name, process, moment).
std::string make_client_key();

class SessionInputs {
 public:
  explicit SessionInputs(transport::Participant& participant, std::string key = make_client_key());

  /// Writes the join (transient-local: it reaches the server even if written before discovery).
  /// In a secure session it first makes the writers the role's permissions allow (an observer's
  /// participant may not even create a SessionControl writer); otherwise every writer exists from
  /// the start, and the server's checks refuse what the role may not do.
  bool join(const std::string& name, Role role);
  /// Blocks (up to `timeout`) until the server's readers of every input topic have matched.
  bool wait_for_server(std::chrono::milliseconds timeout);
  /// Writes the leave and waits (briefly) for the server to acknowledge it; forgets the identity.
  void leave();

  /// Who the server says this client is; 0 and -1 until it has listed it.
  void set_identity(std::uint32_t participant, std::int32_t avatar) {
    id_ = participant;
    avatar_ = avatar;
  }

  // Each returns false if the input could not be written.
  bool move(double vx, double vy) { return avatar_input(AvatarMode::AVATAR_VELOCITY, vx, vy); }
  bool go_to(double x, double y) { return avatar_input(AvatarMode::AVATAR_TARGET, x, y); }
  bool crew(CrewActionKind kind, const std::string& name = {}, double x0 = 0, double y0 = 0, double x1 = 0,
            double y1 = 0, std::int32_t deck = -1);
  bool control(ControlKind kind, std::uint64_t count = 0, double a = 0, double b = 0);
  /// Sets a hazard zone of the scene (designers; docs/hazards.md). visibility_m 0: clear air.
  bool hazard(const std::string& zone, HazardState state, double speed_factor = 1.0, double visibility_m = 0.0,
              double water_depth_m = 0.0);
  /// Sends an avatar input as given (no check): for tests of the server's validation.
  bool send(AvatarInput input) { return avatar_writer_ && avatar_writer_->write(input); }
  /// Sends a heartbeat if one is due (every 0.5 s while joined).
  void heartbeat(std::uint64_t last_tick);

  [[nodiscard]] const std::string& key() const { return key_; }
  [[nodiscard]] std::uint32_t participant_id() const { return id_; }
  [[nodiscard]] std::int32_t avatar() const { return avatar_; }

 private:
  bool avatar_input(AvatarMode mode, double x, double y);
  void make_writers(bool avatar, bool crew, bool control);

  transport::Participant& participant_;
  transport::Writer<JoinPubSubType> join_;
  transport::Writer<LeavePubSubType> leave_;
  transport::Writer<HeartbeatPubSubType> heartbeat_;
  // Null where the role may not publish (secure sessions).
  std::unique_ptr<transport::Writer<AvatarInputPubSubType>> avatar_writer_;
  std::unique_ptr<transport::Writer<CrewActionPubSubType>> crew_;
  std::unique_ptr<transport::Writer<SessionControlPubSubType>> control_;
  std::unique_ptr<transport::Writer<HazardInputPubSubType>> hazard_;
  std::string key_;
  std::uint32_t id_{0};
  std::int32_t avatar_{-1};
  std::uint64_t seq_{0};
  std::chrono::steady_clock::time_point next_heartbeat_{};
};

}  // namespace velos::client
