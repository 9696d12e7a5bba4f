#include "common/scene/HazardPlayer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "common/scene/Populate.hpp"

namespace velos::scene {

using hazard::ZoneState;

HazardPlayer::HazardPlayer(const Scene& scene, nav::DeckNavigation* navigation, const std::vector<std::string>& group_names)
    : navigation_(navigation), zones_(scene.hazards.zones), changes_(scene.hazards.changes),
      avoid_visibility_m_(scene.hazards.avoid_visibility_m) {
  for (const auto& z : zones_) {
    navigation_->set_door_open(z.name, true);
    navigation_->set_door_avoided(z.name, false);
    hazard::ZoneChange passable;
    passable.zone = z.name;
    current_.push_back(passable);
  }
  std::map<std::string, std::vector<Target>> by_group;
  for (const auto& pop : scene.populations) {
    auto& targets = by_group[pop.name];
    for (const auto& name : pop.fallback_targets) {
      const Place p = place_of(scene, name);
      targets.push_back({p.deck, p.centre});
    }
  }
  fallbacks_.resize(group_names.size());
  for (std::size_t id = 0; id < group_names.size(); ++id)
    if (auto it = by_group.find(group_names[id]); it != by_group.end()) fallbacks_[id] = it->second;
  check_.assign(group_names.size(), 0);
}

void HazardPlayer::set_navigation(nav::DeckNavigation* navigation) {
  navigation_ = navigation;
  for (std::size_t z = 0; z < zones_.size(); ++z) {
    navigation_->set_door_open(zones_[z].name, current_[z].state != ZoneState::Impassable);
    navigation_->set_door_avoided(zones_[z].name, avoided(current_[z]));
  }
}

ZoneState HazardPlayer::state(const std::string& zone) const {
  for (const auto& c : current_)
    if (c.zone == zone) return c.state;
  throw std::invalid_argument("no hazard zone '" + zone + "'");
}

double HazardPlayer::zone_factor(const hazard::ZoneChange& c) const {
  if (c.state == ZoneState::Impassable) return 0.0;
  if (c.state == ZoneState::Passable) return 1.0;
  const double k = std::isfinite(c.visibility_m) ? hazard::extinction_from_visibility(c.visibility_m) : 0.0;
  return c.speed_factor * smoke_.factor(k) * wading_.factor(c.water_depth_m);
}

std::string HazardPlayer::check(const hazard::ZoneChange& c) const {
  if (std::none_of(zones_.begin(), zones_.end(), [&](const HazardZone& z) { return z.name == c.zone; })) {
    std::string names;
    for (const auto& z : zones_) names += (names.empty() ? "" : ", ") + z.name;
    return "no hazard zone '" + c.zone.substr(0, 128) + "' in this scene (its zones: " + names + ")";
  }
  if (!(c.speed_factor > 0.0 && c.speed_factor <= 1.0)) return "a speed factor outside (0, 1]";
  if (c.state != ZoneState::Slowed && c.speed_factor != 1.0) return "a speed factor below 1 for a zone that is not slowed";
  if (!(c.visibility_m > 0.0)) return "a visibility that is not above 0 m";
  if (c.state == ZoneState::Passable && std::isfinite(c.visibility_m)) return "a visibility for a passable zone (slowed for smoke)";
  if (!(c.water_depth_m >= 0.0)) return "a negative water depth";
  if (c.state == ZoneState::Passable && c.water_depth_m > 0.0) return "water in a passable zone (slowed for water)";
  if (c.state == ZoneState::Slowed && c.water_depth_m > wading_.deepest)
    return "a slowed zone under more than 0.9 m of water (walking is modelled to 0.9 m: impassable)";
  if (c.state == ZoneState::Slowed && c.speed_factor == 1.0 && !std::isfinite(c.visibility_m) && c.water_depth_m == 0.0)
    return "a slowed zone without a speed factor below 1, a visibility or a water depth";
  return {};
}

bool HazardPlayer::avoided(const hazard::ZoneChange& c) const {
  return c.state == ZoneState::Slowed && c.visibility_m < avoid_visibility_m_;
}


bool HazardPlayer::inside_avoided(std::uint16_t deck, const Vec2& p) const {
  for (std::size_t z = 0; z < zones_.size(); ++z)
    if (zones_[z].deck == deck && avoided(current_[z]) && zones_[z].contains(p)) return true;
  return false;
}

bool HazardPlayer::crosses_avoided(std::uint16_t deck, const std::vector<Vec2>& leg) const {
  for (std::size_t z = 0; z < zones_.size(); ++z) {
    if (zones_[z].deck != deck || !avoided(current_[z])) continue;
    for (std::size_t k = 0; k + 1 < leg.size(); ++k)
      if (zones_[z].meets(leg[k], leg[k + 1])) return true;
  }
  return false;
}

void HazardPlayer::advance(crowd::Simulation& sim) {
  const double now = sim.time() + 0.5 * sim.dt();  // rows due by this tick, whatever the rounding of t
  bool topology = false, speeds = false;
  std::vector<std::size_t> applied;
  auto apply = [&](const hazard::ZoneChange& c, bool from_timeline) {
    const auto z = static_cast<std::size_t>(
        std::find_if(current_.begin(), current_.end(), [&](const hazard::ZoneChange& s) { return s.zone == c.zone; }) - current_.begin());
    const bool was_closed = current_[z].state == ZoneState::Impassable, closed = c.state == ZoneState::Impassable;
    if (was_closed != closed) {
      navigation_->set_door_open(c.zone, !closed);
      topology = true;
    }
    if (avoided(current_[z]) != avoided(c)) {
      navigation_->set_door_avoided(c.zone, avoided(c));
      topology = true;
    }
    current_[z] = c;
    speeds = true;
    HazardRecord rec{sim.time(), c.zone, c.state, zone_factor(c), avoided(c), from_timeline, 0, 0, 0};
    const crowd::Crowd& cr = sim.crowd();
    const HazardZone& zone = zones_[z];
    for (std::size_t i = 0; i < cr.size(); ++i)
      if (cr.deck[i] == zone.deck && cr.on_stair[i] == crowd::kNoStair && cr.status[i] != crowd::AgentStatus::Arrived &&
          cr.status[i] != crowd::AgentStatus::Removed && zone.contains(cr.position[i]))
        ++rec.inside;
    log_.push_back(rec);
    applied.push_back(log_.size() - 1);
  };
  for (const auto& c : live_) apply(c, false);
  live_.clear();
  while (next_ < changes_.size() && changes_[next_].t <= now) apply(changes_[next_++], true);
  if (speeds) {
    std::vector<crowd::SpeedZone> slow;
    for (std::size_t z = 0; z < zones_.size(); ++z)
      if (current_[z].state == ZoneState::Slowed)
        slow.push_back({zones_[z].deck, zones_[z].min, zones_[z].max, zone_factor(current_[z]), zones_[z].outline});
    sim.set_speed_zones(std::move(slow));
  }
  if (topology) {
    sim.topology_changed();
    std::fill(check_.begin(), check_.end(), 1);
  }
  // The rerouting of this tick is credited to the last row applied (or, for people who were on a
  // stair when a zone closed, to the row that closed it, when they step off).
  HazardRecord* credit = applied.empty() ? nullptr : &log_[applied.back()];
  if (!credit) {
    for (auto it = log_.rbegin(); it != log_.rend(); ++it)
      if (it->state == ZoneState::Impassable) {
        credit = &*it;
        break;
      }
  }
  reroute(sim, credit);
}

void HazardPlayer::reroute(crowd::Simulation& sim, HazardRecord* record) {
  const crowd::Crowd& cr = sim.crowd();
  for (std::size_t i = 0; i < cr.size(); ++i) {
    const std::uint32_t id = cr.id[i];
    if (id >= check_.size() || !check_[id]) continue;  // avatars have ids past the scene's agents
    if (cr.status[i] == crowd::AgentStatus::Arrived || cr.status[i] == crowd::AgentStatus::Removed ||
        cr.role[i] == crowd::AgentRole::Avatar) {
      check_[id] = 0;
      continue;
    }
    if (cr.on_stair[i] != crowd::kNoStair) continue;  // checked when it steps off
    check_[id] = 0;
    const std::uint16_t deck = cr.deck[i];
    const Vec2& at = cr.position[i];
    // Smoke turns away only who is not in it yet; of a route across decks the first leg is seen.
    const bool judge_smoke = !inside_avoided(deck, at);
    auto clear = [&](std::uint16_t goal_deck, const Vec2& goal) {
      const auto leg = navigation_->plan_leg(deck, at, goal_deck, goal);
      return leg && !crosses_avoided(deck, leg->corners);
    };
    const bool reachable = navigation_->route_length(deck, at, cr.goal_deck[i], cr.goal[i]).has_value();
    if (reachable && (!judge_smoke || clear(cr.goal_deck[i], cr.goal[i]))) continue;
    // The nearest fallback target that can be reached, clear of smoke if any is.
    std::optional<Target> best;
    bool best_clear = false;
    double best_length = std::numeric_limits<double>::infinity();
    for (const Target& t : fallbacks_[id]) {
      const auto l = navigation_->route_length(deck, at, t.deck, t.at);
      if (!l) continue;
      const bool c = judge_smoke && clear(t.deck, t.at);
      if ((c && !best_clear) || (c == best_clear && *l < best_length)) {
        best = t;
        best_clear = c;
        best_length = *l;
      }
    }
    if (reachable && !best_clear) continue;  // every way is through the smoke: keep to the target
    if (best) {
      const std::uint32_t ids[] = {id};
      sim.redirect(ids, best->deck, best->at);
      sim.record_event(id, crowd::EventKind::Rerouted);
      if (record) ++record->rerouted;
    } else {
      sim.record_event(id, crowd::EventKind::CutOff);
      if (record) ++record->cut_off;
    }
  }
}

}  // namespace velos::scene
