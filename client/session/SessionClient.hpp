#pragma once
/// What a program links to take part in a session: join with a role, read the session's state,
/// move its avatar, act as crew, run the session as a designer. Heartbeats go out by themselves
/// on every poll, so the server keeps the participant while the program polls.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <velosPubSubTypes.h>

#include "client/session/SessionInputs.hpp"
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
  bool move(double vx, double vy) { return inputs_.move(vx, vy); }
  bool go_to(double x, double y) { return inputs_.go_to(x, y); }
  bool crew(CrewActionKind kind, const std::string& name = {}, double x0 = 0, double y0 = 0, double x1 = 0,
            double y1 = 0, std::int32_t deck = -1) {
    return inputs_.crew(kind, name, x0, y0, x1, y1, deck);
  }
  bool control(ControlKind kind, std::uint64_t count = 0, double a = 0, double b = 0) {
    return inputs_.control(kind, count, a, b);
  }
  bool hazard(const std::string& zone, HazardState state, double speed_factor = 1.0, double visibility_m = 0.0,
              double water_depth_m = 0.0) {
    return inputs_.hazard(zone, state, speed_factor, visibility_m, water_depth_m);
  }
  /// Sends an avatar input as given (no check): for tests of the server's validation.
  bool send(AvatarInput input) { return inputs_.send(std::move(input)); }

  /// Polls the view, and sends a heartbeat when one is due.
  bool poll();
  bool wait_and_poll(std::chrono::milliseconds timeout);

  [[nodiscard]] SessionView& view() { return view_; }
  [[nodiscard]] const SessionView& view() const { return view_; }
  [[nodiscard]] const std::string& client_key() const { return inputs_.key(); }
  [[nodiscard]] std::uint32_t participant_id() const { return inputs_.participant_id(); }
  [[nodiscard]] std::int32_t avatar() const { return inputs_.avatar(); }
  [[nodiscard]] bool joined() const { return inputs_.participant_id() != 0; }
  /// Why the last join failed.
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// Whether the server refused the last join (rather than not answering it in time).
  [[nodiscard]] bool rejected_join() const { return rejected_join_; }
  /// Rejections of this participant's inputs seen so far ...
  [[nodiscard]] std::uint64_t rejections() const { return rejections_; }
  /// ... and the inputs they stand for: the server tells of inputs over the rate in one
  /// rejection a second ("...: N refused since the last notice").
  [[nodiscard]] std::uint64_t refused_inputs() const { return refused_inputs_; }
  [[nodiscard]] const std::string& last_rejection() const { return last_rejection_; }

 private:
  void watch(const Event& e);
  void refresh_identity();
  [[nodiscard]] std::uint64_t last_tick() const;

  SessionView view_;
  SessionInputs inputs_;
  bool joining_or_joined_{false};  // after leave(), the session's list may still name this client for a while
  std::string failure_;
  bool rejected_join_{false};
  std::uint64_t rejections_{0};
  std::uint64_t refused_inputs_{0};
  std::string last_rejection_;
};

}  // namespace velos::client
