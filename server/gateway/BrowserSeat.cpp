#include "server/gateway/BrowserSeat.hpp"

namespace velos::gateway {

namespace {

constexpr auto kJoinTimeout = std::chrono::seconds(10);

transport::ParticipantOptions seat_options(transport::ParticipantOptions o, const Invite& who) {
  o.name = "velos-gateway/" + who.name;
  return o;
}

}  // namespace

BrowserSeat::BrowserSeat(const transport::ParticipantOptions& session, const Invite& who)
    : who_(who),
      participant_(std::make_unique<transport::Participant>(seat_options(session, who))),
      inputs_(*participant_),
      deadline_(Clock::now() + kJoinTimeout) {
  if (!inputs_.join(who.name, who.role)) failure_ = "cannot write the join";
}

BrowserSeat::~BrowserSeat() { inputs_.leave(); }

BrowserSeat::Change BrowserSeat::update(const SessionInfo& info, Clock::time_point now) {
  const bool was = joined();
  for (const auto& p : info.participants())
    if (p.client() == inputs_.key()) inputs_.set_identity(p.id(), p.avatar());
  if (joined() && !waiting_.empty() && inputs_.wait_for_server(std::chrono::milliseconds(0))) {
    for (const auto& c : waiting_) write(c);
    waiting_.clear();
  }
  if (!was && joined()) {
    reported_ = true;
    return Change::Joined;
  }
  if (!joined() && !reported_ && (!failure_.empty() || now > deadline_)) {
    if (failure_.empty()) failure_ = "the server did not admit this person within 10 s";
    reported_ = true;
    return Change::Failed;
  }
  return Change::None;
}

std::string BrowserSeat::send(const BrowserCommand& command) {
  if (!failure_.empty()) return "not in the session: " + failure_;
  if (!joined() || !waiting_.empty() || !inputs_.wait_for_server(std::chrono::milliseconds(0))) {
    if (waiting_.size() >= kMaxWaiting) return "not in the session yet, and already " + std::to_string(kMaxWaiting) + " inputs wait";
    waiting_.push_back(command);
    return {};
  }
  return write(command) ? std::string() : "DDS could not write it";
}

bool BrowserSeat::write(const BrowserCommand& command) {
  return std::visit(
      [&](const auto& c) -> bool {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, MoveCommand>) return inputs_.move(c.vx, c.vy);
        else if constexpr (std::is_same_v<T, GoCommand>) return inputs_.go_to(c.x, c.y);
        else if constexpr (std::is_same_v<T, CrewCommand>) return inputs_.crew(c.kind, c.name, c.x0, c.y0, c.x1, c.y1, c.deck);
        else if constexpr (std::is_same_v<T, ControlCommand>) return inputs_.control(c.kind, c.count, c.a, c.b);
        else if constexpr (std::is_same_v<T, HazardCommand>)
          return inputs_.hazard(c.zone, c.state, c.speed_factor, c.visibility_m, c.water_depth_m);
        else return true;
      },
      command);
}

}  // namespace velos::gateway
