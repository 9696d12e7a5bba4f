#include "server/session/SessionHost.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/ship/ShiftedMotion.hpp"
#include "common/scene/SceneError.hpp"
#include "idl/transport/Names.hpp"
#include "idl/transport/Topics.hpp"

namespace velos::server {

namespace {

using transport::role_name;

constexpr std::size_t kMaxText = 128;

bool valid_role(Role r) {
  const auto v = static_cast<int>(r);
  return v >= static_cast<int>(Role::ROLE_OBSERVER) && v <= static_cast<int>(Role::ROLE_PASSENGER);
}

bool finite(double a, double b = 0.0) { return std::isfinite(a) && std::isfinite(b); }

EventKind event_kind(crowd::EventKind k) {
  switch (k) {
    case crowd::EventKind::Started: return EventKind::EVENT_STARTED;
    case crowd::EventKind::Arrived: return EventKind::EVENT_ARRIVED;
    case crowd::EventKind::MiiStarted: return EventKind::EVENT_MII_STARTED;
    case crowd::EventKind::MiiEnded: return EventKind::EVENT_MII_ENDED;
    case crowd::EventKind::NoRoute: return EventKind::EVENT_NO_ROUTE;
    case crowd::EventKind::Rerouted: return EventKind::EVENT_REROUTED;
    case crowd::EventKind::CutOff: return EventKind::EVENT_CUT_OFF;
  }
  return EventKind::EVENT_NO_ROUTE;
}

}  // namespace

const char* topic_of(const Input& input) {
  static constexpr const char* names[] = {"velos/join", "velos/leave", "velos/avatar", "velos/crew", "velos/control", "velos/hazard"};
  return names[input.index()];
}

std::uint32_t sender_of(const Input& input) {
  return std::visit(
      [](const auto& in) -> std::uint32_t {
        if constexpr (std::is_same_v<std::decay_t<decltype(in)>, Join>) return 0;
        else return in.participant();
      },
      input);
}

std::string describe(const Input& input) {
  std::ostringstream o;
  std::visit(
      [&](const auto& in) {
        using T = std::decay_t<decltype(in)>;
        if constexpr (std::is_same_v<T, Join>) {
          o << "join " << in.name() << " as " << role_name(in.role()) << " (client " << in.client() << ")";
        } else if constexpr (std::is_same_v<T, Leave>) {
          o << "leave of participant " << in.participant();
        } else if constexpr (std::is_same_v<T, AvatarInput>) {
          o << "participant " << in.participant() << " moves avatar " << in.avatar()
            << (in.mode() == AvatarMode::AVATAR_TARGET ? " to " : " at velocity ") << in.x() << " " << in.y();
        } else if constexpr (std::is_same_v<T, CrewAction>) {
          o << "participant " << in.participant() << " crew action " << static_cast<int>(in.kind()) << " " << in.name();
        } else if constexpr (std::is_same_v<T, HazardInput>) {
          o << "participant " << in.participant() << " hazard " << in.zone() << " state " << static_cast<int>(in.state())
            << " factor " << in.speed_factor() << " visibility " << in.visibility_m() << " water " << in.water_depth_m();
        } else {
          o << "participant " << in.participant() << " control " << static_cast<int>(in.kind()) << " " << in.count()
            << " " << in.a() << " " << in.b();
        }
      },
      input);
  // Names and keys are the client's: bounded here so that a log or a recording stays bounded.
  std::string text = o.str();
  if (text.size() > 300) text.resize(300);
  return text;
}

SessionHost::SessionHost(scene::Scene scene, HostOptions options)
    : scene_(std::move(scene)),
      options_(options),
      world_(scene::build_world(scene_, nullptr, /*doors_may_open=*/true)),
      run_(new scene::Run(scene::make_run(scene_, world_, options.seed, options.threads))),
      seed_(options.seed),
      status_(options.wait_start ? SessionStatus::SESSION_WAITING : SessionStatus::SESSION_RUNNING),
      speed_(options.speed) {
  index_groups();
  // A client must see an avatar leave (frames show it kRemovedAvatarShown) before its id is another's.
  if (!(run_->sim.config().avatar_reuse_after > kRemovedAvatarShown))
    throw std::logic_error("SessionHost: avatar ids must be reused later than a departed avatar is shown");
  const std::size_t most = static_cast<std::size_t>(transport::kMaxChunks) * transport::kAgentsPerChunk - kMaxAvatarSlots;
  if (run_->sim.crowd().size() > most)
    throw scene::InputError(scene_.file, 0, 0,
                            "a session of " + std::to_string(run_->sim.crowd().size()) + " agents is more than its frames can carry",
                            "at most " + std::to_string(most) + " agents in a live session (velos-sim runs any number)");
}

void SessionHost::index_groups() {
  groups_.clear();
  for (std::uint32_t id = 0; id < run_->group_names.size(); ++id) groups_[run_->group_names[id]].push_back(id);
}

void SessionHost::rebuild_run(std::uint64_t seed) {
  // The new run is built before the old one goes: a seed whose population cannot be placed
  // leaves the session as it was (the caller rejects the input). The world's doors go back to the
  // scene's once it stands (the hazard zones' doors are the new run's hazard player's).
  std::unique_ptr<scene::Run> fresh(new scene::Run(scene::make_run(scene_, world_, seed, options_.threads)));
  auto is_zone = [&](const std::string& name) {
    return std::any_of(scene_.hazards.zones.begin(), scene_.hazards.zones.end(), [&](const scene::HazardZone& z) { return z.name == name; });
  };
  for (const auto& d : scene_.topology.doors)
    if (!is_zone(d.name)) world_.navigation->set_door_open(d.name, d.open);
  run_ = std::move(fresh);
  hazard_rows_seen_ = 0;
  if (!blocked_.empty()) {  // the blocked areas go too
    blocked_.clear();
    rebuild_navigation();
  }
  seed_ = seed;
  index_groups();
  // A changed sea state stays changed.
  if (scene_.motion.source == scene::MotionSourceKind::Rao && world_.motion)
    run_->sim.set_motion(scene::run_motion(scene_, world_, run_->motion_offset));
  avatars_spawned_ = 0;
  for (auto& p : participants_)
    if (p.avatar() >= 0) spawn_avatar(p);
  frame_request_ = info_changed_ = true;
  ++generation_;
  ++resets_;
}

void SessionHost::spawn_avatar(ParticipantInfo& p) {
  // At the scene's point `spawn`, else its first point; the k-th avatar a little aside, on the floor.
  std::uint16_t deck = scene_.geometry.decks.empty() ? 0 : scene_.geometry.decks.front().id;
  Vec2 at = Vec2::Zero();
  if (auto it = scene_.points.find("spawn"); it != scene_.points.end()) {
    deck = it->second.deck;
    at = it->second.at;
  } else if (!scene_.points.empty()) {
    deck = scene_.points.begin()->second.deck;
    at = scene_.points.begin()->second.at;
  }
  const double k = static_cast<double>(avatars_spawned_);
  for (int ring = 0; ring < 8; ++ring) {
    const double r = 0.7 * (ring + (k > 0 ? 1 : 0));
    const double a = k * 2.399963;  // the golden angle: avatars spread around the point
    const Vec2 c = at + r * Vec2(std::cos(a), std::sin(a));
    if (world_.navigation->walkable(deck, c, 0.3)) {
      at = c;
      break;
    }
  }
  crowd::AgentSpec spec;
  spec.position = at;
  spec.deck = deck;
  spec.max_speed = options_.avatar_speed;
  spec.group = 0;
  p.avatar(static_cast<std::int32_t>(run_->sim.add_avatar(spec)));
  ++avatars_spawned_;
}

const ParticipantInfo* SessionHost::participant(std::uint32_t id) const {
  for (const auto& p : participants_)
    if (p.id() == id) return &p;
  return nullptr;
}

Event& SessionHost::emit(EventKind kind, std::uint32_t participant, std::int32_t agent) {
  Event e;
  e.seq(next_event_++);
  e.tick(run_->sim.tick());
  e.sim_time(run_->sim.time());
  e.kind(kind);
  e.agent(agent);
  e.participant(participant);
  events_.push_back(std::move(e));
  return events_.back();
}

void SessionHost::reject(std::uint32_t participant, const std::string& client, const std::string& subject,
                         const std::string& why) {
  Event& e = emit(EventKind::EVENT_REJECTED, participant);
  e.client(client);
  e.subject(subject);
  e.detail(why);
}

void SessionHost::reject_input(const Input& input, const std::string& why) {
  std::string client;
  if (const auto* j = std::get_if<Join>(&input)) client = j->client().substr(0, kMaxText);
  if (const auto* l = std::get_if<Leave>(&input)) client = l->client().substr(0, kMaxText);
  reject(sender_of(input), client, topic_of(input), why);
}

const ParticipantInfo* SessionHost::sender(std::uint32_t id, const char* topic) {
  const ParticipantInfo* p = participant(id);
  if (!p) reject(id, "", topic, "no participant " + std::to_string(id) + " in this session (join first)");
  return p;
}

void SessionHost::apply(const Input& input) {
  if (finished()) {
    reject_input(input, "the session has finished");
    return;
  }
  try {
    std::visit(
        [&](const auto& in) {
          using T = std::decay_t<decltype(in)>;
          if constexpr (std::is_same_v<T, Join>) on_join(in);
          else if constexpr (std::is_same_v<T, Leave>) on_leave(in);
          else if constexpr (std::is_same_v<T, AvatarInput>) on_avatar(in);
          else if constexpr (std::is_same_v<T, CrewAction>) on_crew(in);
          else if constexpr (std::is_same_v<T, HazardInput>) on_hazard(in);
          else on_control(in);
        },
        input);
  } catch (const std::exception& e) {
    // Whatever the core refuses is the client's mistake, not the server's end.
    reject_input(input, e.what());
  }
}

void SessionHost::on_join(const Join& j) {
  if (j.client().empty() || j.client().size() > kMaxText || j.name().size() > kMaxText)
    return reject_input(j, "a join needs a client key of 1 to 128 characters and a name of at most 128");
  if (!valid_role(j.role())) return reject_input(j, "unknown role " + std::to_string(static_cast<int>(j.role())));
  for (const auto& p : participants_)
    if (p.client() == j.client())
      return reject_input(j, "client " + j.client() + " has already joined as participant " + std::to_string(p.id()));
  if (participants_.size() >= options_.max_participants)
    return reject_input(j, "the session is full (" + std::to_string(options_.max_participants) + " participants)");
  // A departed avatar's slot goes to a newcomer only some seconds after it left, so that many
  // joining and leaving at once could fill the frames: bound the slots.
  if (j.role() != Role::ROLE_OBSERVER && run_->sim.avatar_slots() >= kMaxAvatarSlots && !run_->sim.has_reusable_avatar_slot())
    return reject_input(j, std::to_string(kMaxAvatarSlots) + " avatars are in this run or left it in the last " +
                               std::to_string(static_cast<int>(run_->sim.config().avatar_reuse_after)) + " s; join again shortly");
  ParticipantInfo p;
  p.id(take_participant_id());
  p.client(j.client());
  p.name(j.name().empty() ? "participant-" + std::to_string(p.id()) : j.name());
  p.role(j.role());
  p.avatar(-1);
  if (j.role() != Role::ROLE_OBSERVER) spawn_avatar(p);
  joined_at_[p.id()] = now();
  participants_.insert(std::upper_bound(participants_.begin(), participants_.end(), p.id(),
                                        [](std::uint32_t id, const ParticipantInfo& q) { return id < q.id(); }),
                       p);
  Event& e = emit(EventKind::EVENT_JOINED, p.id(), p.avatar());
  e.client(p.client());
  e.subject(role_name(p.role()));
  e.detail(p.name());
  frame_request_ = info_changed_ = true;
}

void SessionHost::remove(std::uint32_t id, const char* why) {
  for (auto it = participants_.begin(); it != participants_.end(); ++it) {
    if (it->id() != id) continue;
    if (it->avatar() >= 0 && run_->sim.is_present_avatar(static_cast<std::uint32_t>(it->avatar())))
      run_->sim.remove_avatar(static_cast<std::uint32_t>(it->avatar()));
    Event& e = emit(EventKind::EVENT_LEFT, id, it->avatar());
    e.client(it->client());
    e.detail(why);
    participants_.erase(it);
    joined_at_.erase(id);
    left_at_[id] = now();
    info_changed_ = true;
    return;
  }
}

std::uint32_t SessionHost::take_participant_id() {
  const double dt = run_->sim.config().dt;
  const auto wait = static_cast<std::uint64_t>(std::ceil(kParticipantReuseAfter / dt - 1e-9));
  for (auto it = left_at_.begin(); it != left_at_.end(); ++it)  // in id order: the lowest first
    if (it->second.first != resets_ || run_->sim.tick() >= it->second.second + wait) {
      const std::uint32_t id = it->first;
      left_at_.erase(it);
      return id;
    }
  return next_participant_++;
}

std::optional<SessionTick> SessionHost::joined_at(std::uint32_t id) const {
  const auto it = joined_at_.find(id);
  if (it == joined_at_.end()) return std::nullopt;
  return it->second;
}

void SessionHost::on_leave(const Leave& l) {
  const ParticipantInfo* p = sender(l.participant(), "velos/leave");
  if (!p) return;
  if (p->client() != l.client()) return reject_input(l, "participant " + std::to_string(p->id()) + " is another client's");
  remove(l.participant(), "left");
}

void SessionHost::time_out(std::uint32_t participant) {
  if (this->participant(participant)) remove(participant, "timed out: no heartbeat");
}

void SessionHost::on_avatar(const AvatarInput& a) {
  const ParticipantInfo* p = sender(a.participant(), "velos/avatar");
  if (!p) return;
  if (p->avatar() < 0) return reject_input(a, "participant " + std::to_string(p->id()) + " has no avatar (an observer)");
  if (static_cast<std::int64_t>(a.avatar()) != p->avatar())
    return reject_input(a, "participant " + std::to_string(p->id()) + " may move only its own avatar (agent " +
                               std::to_string(p->avatar()) + "), not agent " + std::to_string(a.avatar()));
  if (!finite(a.x(), a.y())) return reject_input(a, "avatar input with a coordinate that is not a finite number");
  crowd::AvatarCommand c;
  if (a.mode() == AvatarMode::AVATAR_VELOCITY) c.mode = crowd::AvatarCommand::Mode::Velocity;
  else if (a.mode() == AvatarMode::AVATAR_TARGET) c.mode = crowd::AvatarCommand::Mode::Target;
  else return reject_input(a, "unknown avatar mode " + std::to_string(static_cast<int>(a.mode())));
  c.value = Vec2(a.x(), a.y());
  run_->sim.set_avatar_command(a.avatar(), c);
}

std::uint16_t SessionHost::deck_for(const ParticipantInfo& p, std::int32_t deck) const {
  if (deck >= 0) {
    for (const auto& d : scene_.geometry.decks)
      if (d.id == deck) return d.id;
    throw std::invalid_argument("no deck " + std::to_string(deck) + " in the scene");
  }
  if (p.avatar() >= 0) return run_->sim.crowd().deck[run_->sim.slot_of(static_cast<std::uint32_t>(p.avatar()))];
  return scene_.geometry.decks.empty() ? 0 : scene_.geometry.decks.front().id;
}

void SessionHost::on_crew(const CrewAction& c) {
  const ParticipantInfo* p = sender(c.participant(), "velos/crew");
  if (!p) return;
  if (p->role() != Role::ROLE_CREW && p->role() != Role::ROLE_DESIGNER)
    return reject_input(c, std::string("a ") + role_name(p->role()) + " may not act as crew");
  if (!finite(c.x0(), c.y0()) || !finite(c.x1(), c.y1()))
    return reject_input(c, "crew action with a coordinate that is not a finite number");
  switch (c.kind()) {
    case CrewActionKind::CREW_OPEN_DOOR:
    case CrewActionKind::CREW_CLOSE_DOOR: {
      const bool open = c.kind() == CrewActionKind::CREW_OPEN_DOOR;
      bool known = false;
      for (const auto& d : scene_.topology.doors) known |= d.name == c.name();
      if (!known) return reject_input(c, "no door '" + c.name().substr(0, kMaxText) + "' in the scene");
      if (!world_.navigation->set_door_open(c.name(), open))
        return reject_input(c, "door " + c.name() + " is already " + (open ? "open" : "closed"));
      run_->sim.topology_changed();
      emit(open ? EventKind::EVENT_DOOR_OPENED : EventKind::EVENT_DOOR_CLOSED, p->id()).subject(c.name());
      return;
    }
    case CrewActionKind::CREW_GUIDE_GROUP: {
      const auto g = groups_.find(c.name());
      if (g == groups_.end()) return reject_input(c, "no group '" + c.name().substr(0, kMaxText) + "' in the scene");
      const std::uint16_t deck = deck_for(*p, c.deck());
      const Vec2 target(c.x0(), c.y0());
      if (!world_.navigation->walkable(deck, target, 0.5))
        return reject_input(c, "the guide target is not on the walkable area of deck " + std::to_string(deck));
      run_->sim.redirect(g->second, deck, target);
      Event& e = emit(EventKind::EVENT_GROUP_GUIDED, p->id());
      e.subject(c.name());
      std::ostringstream d;
      d << "to " << target.x() << " " << target.y() << " on deck " << deck;
      e.detail(d.str());
      return;
    }
    case CrewActionKind::CREW_SOUND_ALARM:
      run_->sim.sound_alarm();
      emit(EventKind::EVENT_ALARM, p->id());
      return;
    case CrewActionKind::CREW_BLOCK_AREA:
    case CrewActionKind::CREW_UNBLOCK_AREA:
      block_area(*p, c, c.kind() == CrewActionKind::CREW_BLOCK_AREA);
      return;
  }
  reject_input(c, "unknown crew action " + std::to_string(static_cast<int>(c.kind())));
}

void SessionHost::on_control(const SessionControl& c) {
  const ParticipantInfo* p = sender(c.participant(), "velos/control");
  if (!p) return;
  if (p->role() != Role::ROLE_DESIGNER)
    return reject_input(c, std::string("only a designer may control the session, not a ") + role_name(p->role()));
  if (!finite(c.a(), c.b())) return reject_input(c, "session control with a value that is not a finite number");
  switch (c.kind()) {
    case ControlKind::CONTROL_START:
      if (status_ != SessionStatus::SESSION_WAITING) return reject_input(c, "the session has already started");
      status_ = SessionStatus::SESSION_RUNNING;
      emit(EventKind::EVENT_SESSION_STARTED, p->id());
      break;
    case ControlKind::CONTROL_PAUSE:
      if (status_ != SessionStatus::SESSION_RUNNING) return reject_input(c, "the session is not running");
      status_ = SessionStatus::SESSION_PAUSED;
      emit(EventKind::EVENT_PAUSED, p->id());
      break;
    case ControlKind::CONTROL_RESUME:
      if (status_ != SessionStatus::SESSION_PAUSED && status_ != SessionStatus::SESSION_WAITING)
        return reject_input(c, "the session is not paused");
      status_ = SessionStatus::SESSION_RUNNING;
      steps_pending_ = 0;
      emit(EventKind::EVENT_RESUMED, p->id());
      break;
    case ControlKind::CONTROL_STEP:
      if (status_ == SessionStatus::SESSION_RUNNING) return reject_input(c, "step is for a paused session: pause first");
      if (c.count() < 1 || c.count() > 1'000'000) return reject_input(c, "step needs 1 to 1000000 ticks");
      steps_pending_ += c.count();
      break;
    case ControlKind::CONTROL_SPEED:
      if (!(c.a() == 0.0 || (c.a() >= 0.01 && c.a() <= 1000.0)))
        return reject_input(c, "speed must be 0 (as fast as possible) or in [0.01, 1000] simulated s per s");
      speed_ = c.a();
      emit(EventKind::EVENT_SPEED_CHANGED, p->id()).detail(std::to_string(speed_));
      ++generation_;
      break;
    case ControlKind::CONTROL_STOP:
      status_ = SessionStatus::SESSION_FINISHED;
      emit(EventKind::EVENT_FINISHED, p->id()).detail("stopped by " + p->name());
      break;
    case ControlKind::CONTROL_RESET:
      rebuild_run(c.count());
      emit(EventKind::EVENT_RESET, p->id()).detail("seed " + std::to_string(c.count()));
      break;
    case ControlKind::CONTROL_SEA_STATE:
      if (!(c.a() > 0.0 && c.a() <= 30.0 && c.b() >= 2.0 && c.b() <= 40.0))
        return reject_input(c, "a sea state needs 0 < hs <= 30 m and 2 <= tp <= 40 s");
      set_sea_state(c.a(), c.b(), sea().heading);
      emit(EventKind::EVENT_SEA_STATE_CHANGED, p->id()).detail("hs " + std::to_string(c.a()) + " m, tp " + std::to_string(c.b()) + " s");
      break;
    case ControlKind::CONTROL_HEADING:
      if (!(std::abs(c.a()) <= 1e6)) return reject_input(c, "a heading must be a finite angle in rad");
      set_sea_state(sea().hs, sea().tp, c.a());
      emit(EventKind::EVENT_SEA_STATE_CHANGED, p->id()).detail("heading " + std::to_string(c.a() * 180.0 / std::numbers::pi) + " deg");
      break;
    default:
      return reject_input(c, "unknown session control " + std::to_string(static_cast<int>(c.kind())));
  }
  info_changed_ = true;
}

void SessionHost::rebuild_navigation() {
  // The navigation meshes know only the zones baked into them: the scene's doors, and now the
  // blocked areas as doors that stay closed. The meshes are built again (or read from their cache)
  // and the doors set as they are now; every agent replans.
  scene::Scene sc = scene_;
  for (const auto& b : blocked_) sc.topology.doors.push_back(b);
  auto fresh = scene::build_navigation(sc);
  for (const auto& d : world_.navigation->topology().doors)  // the scene's doors as they are now
    if (std::any_of(scene_.topology.doors.begin(), scene_.topology.doors.end(), [&](const nav::Door& s) { return s.name == d.name; }))
      fresh->set_door_open(d.name, d.open);
  run_->sim.set_navigation(fresh.get());
  if (run_->hazards) run_->hazards->set_navigation(fresh.get());
  world_.navigation = std::move(fresh);
}

void SessionHost::block_area(const ParticipantInfo& p, const CrewAction& c, bool block) {
  const std::uint16_t deck = deck_for(p, c.deck());
  const Vec2 lo(std::min(c.x0(), c.x1()), std::min(c.y0(), c.y1())), hi(std::max(c.x0(), c.x1()), std::max(c.y0(), c.y1()));
  auto same = [&](const nav::Door& b) { return b.deck == deck && (b.min - lo).norm() < 1e-6 && (b.max - hi).norm() < 1e-6; };
  const auto it = std::find_if(blocked_.begin(), blocked_.end(), same);
  if (!block) {
    if (it == blocked_.end()) throw std::invalid_argument("no blocked area with these corners on deck " + std::to_string(deck));
    const std::string name = it->name;
    blocked_.erase(it);
    rebuild_navigation();
    emit(EventKind::EVENT_AREA_UNBLOCKED, p.id()).subject(name);
    return;
  }
  if (it != blocked_.end()) throw std::invalid_argument("that area is already blocked (" + it->name + ")");
  const Vec2 size = hi - lo;
  if (size.minCoeff() < 0.2 || size.maxCoeff() > 20.0 || size.prod() > 400.0)
    throw std::invalid_argument("a blocked area must be 0.2 to 20 m on each side");
  if (blocked_.size() >= 32) throw std::invalid_argument("32 areas are blocked already: unblock one first");
  const crowd::Crowd& cr = run_->sim.crowd();
  std::size_t inside = 0;
  for (std::size_t i = 0; i < cr.size(); ++i)
    if (cr.deck[i] == deck && cr.status[i] != crowd::AgentStatus::Arrived && cr.status[i] != crowd::AgentStatus::Removed &&
        (cr.position[i].array() >= lo.array()).all() && (cr.position[i].array() <= hi.array()).all())
      ++inside;
  if (inside > 0) throw std::invalid_argument(std::to_string(inside) + " people are inside the area: it cannot be blocked on them");
  nav::Door b;
  b.name = "area-" + std::to_string(next_area_++);
  b.deck = deck;
  b.min = lo;
  b.max = hi;
  b.open = false;
  blocked_.push_back(b);
  rebuild_navigation();
  Event& e = emit(EventKind::EVENT_AREA_BLOCKED, p.id());
  e.subject(b.name);
  std::ostringstream d;
  d << lo.x() << " " << lo.y() << " to " << hi.x() << " " << hi.y() << " on deck " << deck;
  e.detail(d.str());
}

void SessionHost::on_hazard(const HazardInput& h) {
  const ParticipantInfo* p = sender(h.participant(), transport::kHazardTopic);
  if (!p) return;
  if (p->role() != Role::ROLE_DESIGNER)
    return reject_input(h, std::string("only a designer may set a hazard, not a ") + role_name(p->role()));
  if (!run_->hazards) return reject_input(h, "this scene has no hazard zones (hazards.zones, docs/hazards.md)");
  if (!std::isfinite(h.speed_factor()) || !std::isfinite(h.visibility_m()) || !std::isfinite(h.water_depth_m()))
    return reject_input(h, "a hazard with a speed factor or visibility that is not a finite number");
  hazard::ZoneChange c;
  c.t = run_->sim.time();
  c.zone = h.zone();
  switch (h.state()) {
    case HazardState::HAZARD_PASSABLE: c.state = hazard::ZoneState::Passable; break;
    case HazardState::HAZARD_SLOWED: c.state = hazard::ZoneState::Slowed; break;
    case HazardState::HAZARD_IMPASSABLE: c.state = hazard::ZoneState::Impassable; break;
    default: return reject_input(h, "unknown hazard state " + std::to_string(static_cast<int>(h.state())));
  }
  c.speed_factor = h.speed_factor();
  c.water_depth_m = h.water_depth_m();
  if (h.visibility_m() > 0.0) c.visibility_m = h.visibility_m();
  else if (h.visibility_m() < 0.0) return reject_input(h, "a negative visibility: give m > 0, or 0 for clear air");
  if (std::string why = run_->hazards->check(c); !why.empty()) return reject_input(h, why);
  run_->hazards->set(c);
  Event& e = emit(EventKind::EVENT_HAZARD_CHANGED, p->id());
  e.subject(c.zone);
  std::ostringstream d;
  d << hazard::to_string(c.state);
  if (c.state == hazard::ZoneState::Slowed && c.speed_factor != 1.0) d << ", speed factor " << c.speed_factor;
  if (std::isfinite(c.visibility_m)) d << ", visibility " << c.visibility_m << " m";
  if (c.water_depth_m > 0.0) d << ", water " << c.water_depth_m << " m";
  e.detail(d.str());
}

SessionHost::SeaState SessionHost::sea() const {
  if (scene_.motion.source != scene::MotionSourceKind::Rao) return {};  // still water, or a record
  return {scene_.motion.spectrum.hs, scene_.motion.spectrum.tp, scene_.motion.heading_deg * std::numbers::pi / 180.0};
}

void SessionHost::set_sea_state(double hs, double tp, double heading_rad) {
  if (scene_.motion.source != scene::MotionSourceKind::Rao)
    throw std::invalid_argument("the sea state can change only in a scene whose ship motion comes from RAOs "
                                "(ship_motion.source: rao); this one's does not");
  heading_rad = std::remainder(heading_rad, 2.0 * std::numbers::pi);  // any finite angle, to (-pi, pi]
  scene::Scene changed = scene_;
  changed.motion.spectrum.hs = hs;
  changed.motion.spectrum.tp = tp;
  changed.motion.heading_deg = heading_rad * 180.0 / std::numbers::pi;
  scene::World record;  // only its motion: built before anything changes, so a failure changes nothing
  scene::build_motion(changed, record);
  scene_.motion = changed.motion;
  world_.motion = record.motion;
  world_.variance_outside_rao = record.variance_outside_rao;
  // The new sea from the run's own point in the record: the waves change, the clock does not.
  run_->sim.set_motion(scene::run_motion(scene_, world_, run_->motion_offset));
}

bool SessionHost::wants_step() const {
  return status_ == SessionStatus::SESSION_RUNNING || (status_ != SessionStatus::SESSION_FINISHED && steps_pending_ > 0);
}

bool SessionHost::step() {
  if (!wants_step()) return false;
  if (status_ != SessionStatus::SESSION_RUNNING) --steps_pending_;
  run_->step();
  collect_hazard_rows();
  collect_simulation_events();
  if (scene::run_finished(scene_, run_->sim)) {
    status_ = SessionStatus::SESSION_FINISHED;
    emit(EventKind::EVENT_FINISHED).detail(run_->sim.all_arrived() ? "everyone arrived" : "the scene's duration passed");
    info_changed_ = true;
  }
  return true;
}

void SessionHost::collect_hazard_rows() {
  // The scene's time-table rows the step applied, as events like a designer's hazard input (whose
  // event was emitted when it was taken): the page and the recording's pictures draw them.
  if (!run_->hazards) return;
  const auto& log = run_->hazards->log();
  for (; hazard_rows_seen_ < log.size(); ++hazard_rows_seen_) {
    const scene::HazardRecord& h = log[hazard_rows_seen_];
    if (!h.from_timeline) continue;
    std::ostringstream d;
    d << hazard::to_string(h.state) << " (time table)";
    if (h.state == hazard::ZoneState::Slowed) d << ", speed factor " << h.speed_factor << (h.avoided ? ", avoided" : "");
    Event& e = emit(EventKind::EVENT_HAZARD_CHANGED);
    e.subject(h.zone);
    e.detail(d.str());
  }
}

void SessionHost::collect_simulation_events() {
  // Starts are left out: a crowd of 100,000 would send as many events in one tick.
  for (const crowd::Event& e : run_->sim.events())
    if (e.kind != crowd::EventKind::Started) emit(event_kind(e.kind), 0, static_cast<std::int32_t>(e.agent));
}

SessionInfo SessionHost::session_info() const {
  SessionInfo s;
  s.scene(scene_.name);
  s.scene_file(std::filesystem::absolute(scene_.file).string());
  s.scene_case(scene_.case_name);
  s.seed(seed_);
  s.dt(scene_.dt);
  s.tick(run_->sim.tick());
  s.sim_time(run_->sim.time());
  s.status(status_);
  s.agents(static_cast<std::uint32_t>(run_->sim.crowd().size()));
  s.arrived(static_cast<std::uint32_t>(run_->sim.crowd().arrived_count()));
  s.speed(speed_);
  const SeaState now = sea();
  s.hs(now.hs);
  s.tp(now.tp);
  s.heading(now.heading);
  s.participants(participants_);
  return s;
}

std::vector<Event> SessionHost::take_events() { return std::exchange(events_, {}); }
bool SessionHost::take_frame_request() { return std::exchange(frame_request_, false); }
bool SessionHost::take_info_changed() { return std::exchange(info_changed_, false); }

}  // namespace velos::server
