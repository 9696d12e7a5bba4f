#pragma once
/// A session client on a participant of its own, joined with retries.
///
/// Under load (tens of participants starting and ending at once over shared memory) Fast DDS 2.9
/// sometimes never completes one participant's discovery: its receive thread spins on a buffer of
/// a process that has ended ("Error receiving data: No such file or directory"), and the join
/// finds no session. A fresh participant does not inherit that state. So a join that is not
/// admitted within an attempt's window leaves, drops its participant and starts again on a new
/// one, each window twice the last, all inside the caller's timeout (docs/sessions.md).
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "client/session/SessionClient.hpp"
#include "idl/transport/Participant.hpp"

namespace velos::client {

/// The windows of a join's attempts: `first`, then twice the last, the last attempt taking what is
/// left of `total` (never a window shorter than `first` at the end). Their sum is `total`.
std::vector<std::chrono::milliseconds> join_windows(std::chrono::milliseconds total, std::chrono::milliseconds first);

class JoiningClient {
 public:
  /// Called on every new SessionClient, before it joins: where a program sets its callbacks.
  using Setup = std::function<void(SessionClient&)>;

  JoiningClient(transport::ParticipantOptions participant, ViewOptions view, Setup setup = {});
  JoiningClient(const JoiningClient&) = delete;
  JoiningClient& operator=(const JoiningClient&) = delete;

  /// Joins as `name` with `role` within `timeout`, retrying on a fresh participant as above. False
  /// on timeout or when the server rejects the join (no retry then); failure() says which.
  bool join(const std::string& name, Role role, std::chrono::milliseconds timeout,
            std::chrono::milliseconds first_window = std::chrono::seconds(2));

  [[nodiscard]] SessionClient& client() { return *client_; }
  [[nodiscard]] transport::Participant& participant() { return *participant_; }
  /// Attempts the last join() made (1 if the first participant got in).
  [[nodiscard]] int attempts() const { return attempts_; }
  [[nodiscard]] const std::string& failure() const { return client_->failure(); }

 private:
  void renew();

  transport::ParticipantOptions participant_options_;
  ViewOptions view_options_;
  Setup setup_;
  std::unique_ptr<transport::Participant> participant_;
  std::unique_ptr<SessionClient> client_;  // after participant_: its readers and writers go first
  int attempts_{0};
};

}  // namespace velos::client
