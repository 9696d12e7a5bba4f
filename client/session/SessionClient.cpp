#include "client/session/SessionClient.hpp"

#include "idl/transport/Names.hpp"
#include "idl/transport/RefusedNotice.hpp"
#include "idl/transport/Topics.hpp"

namespace velos::client {

bool parse_role(const std::string& name, Role& out) {
  for (Role r : {Role::ROLE_OBSERVER, Role::ROLE_DESIGNER, Role::ROLE_CREW, Role::ROLE_PASSENGER})
    if (name == transport::role_name(r)) {
      out = r;
      return true;
    }
  return false;
}

SessionClient::SessionClient(transport::Participant& p, ViewOptions view) : view_(p, view), inputs_(p) {
  view_.on_event = [this](const Event& e) { watch(e); };
}

void SessionClient::watch(const Event& e) {
  if (e.kind() != EventKind::EVENT_REJECTED) return;
  const std::uint32_t id = inputs_.participant_id();
  const bool mine = (id != 0 && e.participant() == id) || e.client() == inputs_.key();
  if (!mine) return;
  ++rejections_;
  refused_inputs_ += transport::refused_count(e.detail());
  last_rejection_ = e.subject() + ": " + e.detail();
  if (id == 0) {
    failure_ = "the server rejected the join: " + e.detail();
    rejected_join_ = true;
  }
}

bool SessionClient::join(const std::string& name, Role role, std::chrono::milliseconds timeout) {
  failure_.clear();
  rejected_join_ = false;
  joining_or_joined_ = true;
  if (!inputs_.join(name, role)) {
    failure_ = "cannot write the join";
    return false;
  }
  const bool listed = transport::wait_until(
      [&] {
        view_.poll();
        if (!failure_.empty()) return true;
        refresh_identity();
        return joined();
      },
      timeout);
  if (!failure_.empty()) return false;
  if (!listed) {
    failure_ = view_.servers() ? "the server did not admit this client in time" : "no session found on this domain";
    return false;
  }
  inputs_.wait_for_server(std::chrono::seconds(2));
  inputs_.heartbeat(last_tick());
  return true;
}

void SessionClient::leave() {
  inputs_.leave();
  joining_or_joined_ = false;
}

std::uint64_t SessionClient::last_tick() const { return view_.frame() ? view_.frame()->tick : 0; }

void SessionClient::refresh_identity() {
  // A reset respawns the avatars (their ids may change): the session's list is the truth.
  if (!joining_or_joined_ || !view_.session()) return;
  for (const auto& p : view_.session()->participants())
    if (p.client() == inputs_.key()) {
      inputs_.set_identity(p.id(), p.avatar());
      return;
    }
}

bool SessionClient::poll() {
  const bool any = view_.poll();
  refresh_identity();
  inputs_.heartbeat(last_tick());
  return any;
}

bool SessionClient::wait_and_poll(std::chrono::milliseconds timeout) {
  const bool any = view_.wait_and_poll(timeout);
  refresh_identity();
  inputs_.heartbeat(last_tick());
  return any;
}

}  // namespace velos::client
