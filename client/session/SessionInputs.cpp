#include "client/session/SessionInputs.hpp"

#include <unistd.h>

#include <ctime>

#include "idl/transport/Topics.hpp"

namespace velos::client {

std::string make_client_key() {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  static unsigned counter = 0;  // several clients in one process (the gateway) within one nanosecond
  std::string key = host;
  key.append("-").append(std::to_string(getpid())).append("-").append(std::to_string(ts.tv_nsec));
  key.append("-").append(std::to_string(++counter));
  return key;
}

SessionInputs::SessionInputs(transport::Participant& p, std::string key)
    : participant_(p),
      join_(p, transport::kJoinTopic, transport::kJoinWriterQos),
      leave_(p, transport::kLeaveTopic, transport::kInputWriterQos),
      heartbeat_(p, transport::kHeartbeatTopic, transport::kHeartbeatQos),
      key_(std::move(key)) {
  if (!p.secure()) make_writers(true, true, true);
}

void SessionInputs::make_writers(bool avatar, bool crew, bool control) {
  if (avatar && !avatar_writer_)
    avatar_writer_ = std::make_unique<transport::Writer<AvatarInputPubSubType>>(participant_, transport::kAvatarTopic, transport::kInputWriterQos);
  if (crew && !crew_) crew_ = std::make_unique<transport::Writer<CrewActionPubSubType>>(participant_, transport::kCrewTopic, transport::kInputWriterQos);
  if (control && !control_)
    control_ = std::make_unique<transport::Writer<SessionControlPubSubType>>(participant_, transport::kControlTopic, transport::kInputWriterQos);
  if (control && !hazard_)
    hazard_ = std::make_unique<transport::Writer<HazardInputPubSubType>>(participant_, transport::kHazardTopic, transport::kInputWriterQos);
}

bool SessionInputs::join(const std::string& name, Role role) {
  // What each role's permissions let it publish (tools/velos-invite writes the same).
  if (participant_.secure())
    make_writers(role != Role::ROLE_OBSERVER, role == Role::ROLE_CREW || role == Role::ROLE_DESIGNER, role == Role::ROLE_DESIGNER);
  Join j;
  j.client(key_);
  j.name(name);
  j.role(role);
  return join_.write(j);
}

bool SessionInputs::wait_for_server(std::chrono::milliseconds timeout) {
  // Inputs are volatile: one written before the server's reader matched would be lost.
  auto matched = [](const auto& w) { return !w || w->matched() > 0; };
  return transport::wait_until([&] { return matched(avatar_writer_) && matched(crew_) && matched(control_) && matched(hazard_) && leave_.matched() > 0; },
                               timeout);
}

void SessionInputs::leave() {
  if (!id_) return;
  Leave l;
  l.client(key_);
  l.participant(id_);
  leave_.write(l);
  leave_.wait_for_acknowledgments(std::chrono::seconds(2));
  id_ = 0;
  avatar_ = -1;
}

bool SessionInputs::avatar_input(AvatarMode mode, double x, double y) {
  AvatarInput a;
  a.participant(id_);
  a.seq(++seq_);
  a.avatar(static_cast<uint32_t>(avatar_));
  a.mode(mode);
  a.x(x);
  a.y(y);
  return avatar_writer_ && avatar_writer_->write(a);
}

bool SessionInputs::crew(CrewActionKind kind, const std::string& name, double x0, double y0, double x1, double y1,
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
  return crew_ && crew_->write(c);
}

bool SessionInputs::control(ControlKind kind, std::uint64_t count, double a, double b) {
  SessionControl c;
  c.participant(id_);
  c.seq(++seq_);
  c.kind(kind);
  c.count(count);
  c.a(a);
  c.b(b);
  return control_ && control_->write(c);
}

bool SessionInputs::hazard(const std::string& zone, HazardState state, double speed_factor, double visibility_m, double water_depth_m) {
  HazardInput h;
  h.participant(id_);
  h.seq(++seq_);
  h.zone(zone);
  h.state(state);
  h.speed_factor(speed_factor);
  h.visibility_m(visibility_m);
  h.water_depth_m(water_depth_m);
  return hazard_ && hazard_->write(h);
}

void SessionInputs::heartbeat(std::uint64_t last_tick) {
  const auto now = std::chrono::steady_clock::now();
  if (!id_ || now < next_heartbeat_) return;
  Heartbeat h;
  h.client(key_);
  h.participant(id_);
  h.last_tick(last_tick);
  heartbeat_.write(h);
  next_heartbeat_ = now + std::chrono::milliseconds(500);
}

}  // namespace velos::client
