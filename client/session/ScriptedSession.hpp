#pragma once
/// A script's view of a live session: the runner's Session over a SessionClient. Quantities come
/// from the newest whole frame (agents that are not avatars), the session state and the events.
#include <cstdint>
#include <functional>
#include <string_view>

#include "client/script/ScriptRunner.hpp"
#include "client/session/SessionClient.hpp"

namespace velos::client {

class ScriptedSession final : public script::Session {
 public:
  explicit ScriptedSession(SessionClient& client);
  /// Gives the client back its own callbacks (these ones point at this object).
  ~ScriptedSession() override;
  ScriptedSession(const ScriptedSession&) = delete;
  ScriptedSession& operator=(const ScriptedSession&) = delete;

  void perform(const script::Action& a) override;
  bool advance(std::chrono::milliseconds budget) override;
  [[nodiscard]] double value(std::string_view name) const override;
  [[nodiscard]] bool flag(std::string_view name) const override;

 private:
  void count(const Event& e);
  void count(const WholeFrame& f);

  SessionClient& client_;
  std::function<void(const Event&)> previous_on_event_;
  std::function<void(const WholeFrame&)> previous_on_frame_;
  std::uint64_t mii_{0}, events_{0};
  std::uint64_t agents_{0}, arrived_{0}, moving_{0}, interrupted_{0}, waiting_{0};
};

}  // namespace velos::client
