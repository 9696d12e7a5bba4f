#include "render/timeline/Timeline.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace velos::render {

Timeline::Timeline(const scene::Scene& scene) {
  for (const auto& d : scene.topology.doors) {
    door_names_.push_back(d.name);
    doors_at_start_.push_back(d.open);
  }
  hud_.case_name = scene.name + (scene.case_name.empty() ? "" : " / " + scene.case_name);
  if (scene.motion.source == scene::MotionSourceKind::History) hud_.motion = "motion history";
  if (scene.motion.source == scene::MotionSourceKind::Accelerometer) hud_.motion = "accelerometer record";
  if (scene.motion.source == scene::MotionSourceKind::Rao) {
    still_.hs = scene.motion.spectrum.hs;
    still_.tp = scene.motion.spectrum.tp;
    still_.heading = scene.motion.heading_deg * M_PI / 180.0;
  }
}

void Timeline::add(Sample s) {
  if (!std::isfinite(s.t) || (!samples_.empty() && s.t <= samples_.back().t)) return;
  std::sort(s.agents.begin(), s.agents.end(), [](const AgentSample& a, const AgentSample& b) { return a.id < b.id; });
  // An agent listed twice (a run's last tick is sampled twice) is one person.
  s.agents.erase(std::unique(s.agents.begin(), s.agents.end(), [](const AgentSample& a, const AgentSample& b) { return a.id == b.id; }),
                 s.agents.end());
  samples_.push_back(std::move(s));
}

void Timeline::change(Change c) {
  // Changes come in time order from every source; keep them so even if one arrives late.
  auto it = std::upper_bound(changes_.begin(), changes_.end(), c.t, [](double t, const Change& x) { return t < x.t; });
  changes_.insert(it, std::move(c));
}

void Timeline::door(double t, const std::string& name, bool open) {
  for (std::size_t i = 0; i < door_names_.size(); ++i)
    if (door_names_[i] == name) change({t, Change::Kind::Door, i, open, {}, {}, 0});
}

void Timeline::block(double t, const BlockedArea& area, const std::string& name, bool blocked) {
  change({t, blocked ? Change::Kind::Block : Change::Kind::Unblock, 0, false, area, name, 0});
}

void Timeline::mii(double t) { change({t, Change::Kind::Mii, 0, false, {}, {}, 0}); }
void Timeline::name(double t, std::uint32_t agent, const std::string& text) { change({t, Change::Kind::Name, 0, false, {}, text, agent}); }
void Timeline::unname(double t, std::uint32_t agent) { change({t, Change::Kind::Unname, 0, false, {}, {}, agent}); }
void Timeline::reset(double t) { change({t, Change::Kind::Reset, 0, false, {}, {}, 0}); }

namespace {

float lerp(float a, float b, double u) { return static_cast<float>(a + (b - a) * u); }

BodyLook look_of(const AgentSample& a) {
  if (a.avatar) return BodyLook::Avatar;
  switch (a.status) {
    case sample_status::kWaiting: return BodyLook::Waiting;
    case sample_status::kInterrupted: return BodyLook::Interrupted;
    case sample_status::kArrived: return BodyLook::Arrived;
    default: return BodyLook::Moving;
  }
}

}  // namespace

ViewState Timeline::at(double t) const {
  ViewState v;
  v.hud = hud_;
  v.doors_open = doors_at_start_;
  if (samples_.empty()) return v;
  t = std::clamp(t, begin(), end());
  v.t = t;

  std::map<std::string, BlockedArea> blocked;
  std::map<std::uint32_t, std::string> names;
  std::vector<std::string> carried;  // names of the avatars respawned by the last reset, in order
  for (const auto& c : changes_) {
    if (c.t > t) break;
    switch (c.kind) {
      case Change::Kind::Door: v.doors_open[c.index] = c.open; break;
      case Change::Kind::Block: blocked[c.text] = c.area; break;
      case Change::Kind::Unblock: blocked.erase(c.text); break;
      case Change::Kind::Mii: ++v.hud.miis; break;
      case Change::Kind::Name: names[c.agent] = c.text; break;
      case Change::Kind::Unname: names.erase(c.agent); break;
      case Change::Kind::Reset:
        v.doors_open = doors_at_start_;
        blocked.clear();
        // The participants stay: the host spawns their avatars again, in the order it spawned
        // them, after the new run's crowd (SessionHost::rebuild_run); no join says so.
        carried.clear();
        for (const auto& [agent, text] : names) carried.push_back(text);
        names.clear();
        v.hud.miis = 0;
        break;
    }
  }
  for (const auto& [n, a] : blocked) v.blocked.push_back(a);

  // The samples around t: s0 at or before it, s1 after it (or s0 again at the end).
  auto after = std::upper_bound(samples_.begin(), samples_.end(), t, [](double x, const Sample& s) { return x < s.t; });
  const Sample& s1 = after == samples_.end() ? samples_.back() : *after;
  const Sample& s0 = after == samples_.begin() ? s1 : *(after - 1);
  const double u = s1.t > s0.t ? (t - s0.t) / (s1.t - s0.t) : 0.0;

  const ShipSample ship0 = s0.ship.value_or(still_), ship1 = s1.ship.value_or(still_);
  v.ship_translation = ship0.translation + u * (ship1.translation - ship0.translation);
  v.ship_rotation = ship0.rotation + u * (ship1.rotation - ship0.rotation);
  const ShipSample& sea = u < 0.5 ? ship0 : ship1;
  v.hud.hs = sea.hs;
  v.hud.tp = sea.tp;
  v.hud.heading = sea.heading;

  v.bodies.reserve(s0.agents.size());
  auto it1 = s1.agents.begin();
  for (const AgentSample& a : s0.agents) {
    while (it1 != s1.agents.end() && it1->id < a.id) ++it1;
    const AgentSample* b = (it1 != s1.agents.end() && it1->id == a.id) ? &*it1 : nullptr;
    // The nearer sample says what the agent is doing; positions blend where both have it on one deck.
    const AgentSample& now = (b && u >= 0.5) ? *b : a;
    if (now.status == sample_status::kRemoved) continue;
    Body body;
    body.id = a.id;
    body.deck = now.deck;
    float x = now.x, y = now.y, vx = now.vx, vy = now.vy;
    if (b && b->deck == a.deck) {
      x = lerp(a.x, b->x, u);
      y = lerp(a.y, b->y, u);
      vx = lerp(a.vx, b->vx, u);
      vy = lerp(a.vy, b->vy, u);
    }
    body.at = Vec2(x, y);
    const double speed = std::hypot(vx, vy);
    body.speed = speed;
    if (speed > 0.05) body.heading = std::atan2(vy, vx);
    else if (b) body.heading = std::atan2(b->y - a.y, b->x - a.x);
    body.look = look_of(now);
    body.group = a.id < groups_.size() ? groups_[a.id] : 0;
    if (!now.avatar) {
      ++v.hud.total;
      if (now.status == sample_status::kArrived) ++v.hud.arrived;
    }
    v.bodies.push_back(body);
  }
  if (!carried.empty()) {
    std::size_t k = 0;
    for (const AgentSample& a : s0.agents)
      if (a.avatar && !names.count(a.id) && k < carried.size()) names[a.id] = carried[k++];
  }
  for (const auto& [agent, text] : names) v.labels.push_back({agent, text});
  return v;
}

}  // namespace velos::render
