#include "client/session/SessionClient.hpp"

#include <unistd.h>

#include <ctime>

#include "idl/transport/Names.hpp"
#include "idl/transport/Topics.hpp"

namespace velos::client {

namespace {

std::string make_key() {
  // Unique on this host and across hosts: the host name, the process, and the moment.
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  std::string key = host;
  key.append("-").append(std::to_string(getpid())).append("-").append(std::to_string(ts.tv_nsec));
  return key;
}

}  // namespace

bool parse_role(const std::string& name, Role& out) {
  for (Role r : {Role::ROLE_OBSERVER, Role::ROLE_DESIGNER, Role::ROLE_CREW, Role::ROLE_PASSENGER})
    if (name == transport::role_name(r)) {
      out = r;
      return true;
    }
  return false;
}

SessionClient::SessionClient(transport::Participant& p, ViewOptions view)
    : view_(p, view),
      join_(p, transport::kJoinTopic, transport::kJoinWriterQos),
      leave_(p, transport::kLeaveTopic, transport::kInputQos),
      heartbeat_(p, transport::kHeartbeatTopic, transport::kHeartbeatQos),
      avatar_writer_(p, transport::kAvatarTopic, transport::kInputQos),
      crew_(p, transport::kCrewTopic, transport::kInputQos),
      control_(p, transport::kControlTopic, transport::kInputQos),
      key_(make_key()) {
  view_.on_event = [this](const Event& e) { watch(e); };
}

void SessionClient::watch(const Event& e) {
  if (e.kind() != EventKind::EVENT_REJECTED) return;
  const bool mine = (id_ != 0 && e.participant() == id_) || e.client() == key_;
  if (!mine) return;
  ++rejections_;
  last_rejection_ = e.subject() + ": " + e.detail();
  if (id_ == 0) failure_ = "the server rejected the join: " + e.detail();
}

bool SessionClient::join(const std::string& name, Role role, std::chrono::milliseconds timeout) {
  failure_.clear();
  Join j;
  j.client(key_);
  j.name(name);
  j.role(role);
  // The join is transient-local: it reaches the server even if written before discovery ends.
  if (!join_.write(j)) {
    failure_ = "cannot write the join";
    return false;
  }
  const bool listed = transport::wait_until(
      [&] {
        view_.poll();
        if (!failure_.empty()) return true;
        if (!view_.session()) return false;
        for (const auto& p : view_.session()->participants())
          if (p.client() == key_) {
            id_ = p.id();
            avatar_ = p.avatar();
            return true;
          }
        return false;
      },
      timeout);
  if (!failure_.empty()) return false;
  if (!listed) {
    failure_ = view_.servers() ? "the server did not admit this client in time" : "no session found on this domain";
    return false;
  }
  // Inputs are volatile: wait (briefly) until the server's readers know the writers.
  transport::wait_until([&] { return avatar_writer_.matched() > 0 && crew_.matched() > 0 && control_.matched() > 0 &&
                                     leave_.matched() > 0; },
                        std::chrono::seconds(2));
  heartbeat();
  return true;
}

void SessionClient::leave() {
  if (!id_) return;
  Leave l;
  l.client(key_);
  l.participant(id_);
  leave_.write(l);
  leave_.wait_for_acknowledgments(std::chrono::seconds(2));
  id_ = 0;
  avatar_ = -1;
}

bool SessionClient::send(AvatarInput a) { return avatar_writer_.write(a); }

bool SessionClient::avatar_input(AvatarMode mode, double x, double y) {
  AvatarInput a;
  a.participant(id_);
  a.seq(++seq_);
  a.avatar(static_cast<uint32_t>(avatar_));
  a.mode(mode);
  a.x(x);
  a.y(y);
  return avatar_writer_.write(a);
}

bool SessionClient::move(double vx, double vy) { return avatar_input(AvatarMode::AVATAR_VELOCITY, vx, vy); }
bool SessionClient::go_to(double x, double y) { return avatar_input(AvatarMode::AVATAR_TARGET, x, y); }

bool SessionClient::crew(CrewActionKind kind, const std::string& name, double x0, double y0, double x1, double y1,
                         std::int32_t deck) {
  CrewAction c;
  c.participant(id_);
  c.seq(++seq_);
  c.kind(kind);
  c.name(name);
  c.x0(x0);
  c.y0(y0);
  c.x1(x1);
  c.y1(y1);
  c.deck(deck);
  return crew_.write(c);
}

bool SessionClient::control(ControlKind kind, std::uint64_t count, double a, double b) {
  SessionControl c;
  c.participant(id_);
  c.seq(++seq_);
  c.kind(kind);
  c.count(count);
  c.a(a);
  c.b(b);
  return control_.write(c);
}

void SessionClient::heartbeat() {
  const auto now = std::chrono::steady_clock::now();
  if (!id_ || now < next_heartbeat_) return;
  Heartbeat h;
  h.client(key_);
  h.participant(id_);
  h.last_tick(view_.frame() ? view_.frame()->tick : 0);
  heartbeat_.write(h);
  next_heartbeat_ = now + std::chrono::milliseconds(500);
}

void SessionClient::refresh_identity() {
  // A reset respawns the avatars (their ids may change): the session's list is the truth.
  if (!id_ || !view_.session()) return;
  for (const auto& p : view_.session()->participants())
    if (p.client() == key_) {
      id_ = p.id();
      avatar_ = p.avatar();
      return;
    }
}

bool SessionClient::poll() {
  const bool any = view_.poll();
  refresh_identity();
  heartbeat();
  return any;
}

bool SessionClient::wait_and_poll(std::chrono::milliseconds timeout) {
  const bool any = view_.wait_and_poll(timeout);
  refresh_identity();
  heartbeat();
  return any;
}

}  // namespace velos::client
