#pragma once
/// Runs a Script against a session: the timeline of actions, waits and expectations.
#include <chrono>
#include <functional>
#include <string>

#include "client/script/Script.hpp"

namespace velos::client::script {

/// What the runner drives; the DDS client implements it. Its Quantities are the newest news
/// taken by advance(): a condition sees the session as last heard from, not as it is now.
class Session : public Quantities {
 public:
  /// Sends the action to the session.
  virtual void perform(const Action& a) = 0;
  /// Waits up to `budget` for news and takes it. False if the session is gone (finished or
  /// lost); the runner then calls advance() no more, but still reads the last values.
  virtual bool advance(std::chrono::milliseconds budget) = 0;
};

struct RunResult {
  bool ok{false};
  /// On failure, where and why, e.g. "script.yaml:7: expect failed: arrived >= 18 (arrived = 12)".
  std::string message;
};

/// Runs the steps in order and stops at the first failure: an `expect` that does not hold, or a
/// wait (`at`, `wait until`, `wait`) still unmet when `deadline` passes or the session ends. A
/// session that has ended may still satisfy a wait: its last values are checked once more.
/// Waits call advance() with budgets of at most 50 ms. `log` gets one line per performed action,
/// e.g. "t=12.50 s: open door D3". An exception from the session fails the step it came from.
RunResult run_script(const Script& script, Session& session, std::chrono::steady_clock::time_point deadline,
                     const std::function<void(const std::string&)>& log = {});

}  // namespace velos::client::script
