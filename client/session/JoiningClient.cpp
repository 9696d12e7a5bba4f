#include "client/session/JoiningClient.hpp"

#include <algorithm>

namespace velos::client {

std::vector<std::chrono::milliseconds> join_windows(std::chrono::milliseconds total, std::chrono::milliseconds first) {
  std::vector<std::chrono::milliseconds> windows;
  first = std::max(first, std::chrono::milliseconds(1));
  auto left = total;
  for (auto window = first; left.count() > 0; window *= 2) {
    // What would remain after this window is too short for an attempt of its own: take it too.
    const auto take = left - window < first ? left : window;
    windows.push_back(take);
    left -= take;
  }
  return windows;
}

JoiningClient::JoiningClient(transport::ParticipantOptions participant, ViewOptions view, Setup setup)
    : participant_options_(std::move(participant)), view_options_(view), setup_(std::move(setup)) {
  renew();
}

void JoiningClient::renew() {
  client_.reset();
  participant_.reset();
  participant_ = std::make_unique<transport::Participant>(participant_options_);
  client_ = std::make_unique<SessionClient>(*participant_, view_options_);
  if (setup_) setup_(*client_);
}

bool JoiningClient::join(const std::string& name, Role role, std::chrono::milliseconds timeout,
                         std::chrono::milliseconds first_window) {
  attempts_ = 0;
  for (const auto window : join_windows(timeout, first_window)) {
    if (attempts_++ > 0) {
      // Should the server admit the abandoned participant after all, it also reads its leave.
      client_->leave();
      renew();
    }
    if (client_->join(name, role, window)) return true;
    if (client_->rejected_join()) return false;
  }
  return false;
}

}  // namespace velos::client
