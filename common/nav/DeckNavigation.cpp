#include "common/nav/DeckNavigation.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace velos::nav {

DeckGeometry build_deck(std::uint16_t id, double floor_z, const TriangleMesh& mesh, const NavMeshParams& params,
                        const std::vector<Door>& doors, double field_resolution) {
  std::vector<DoorZone> zones;
  for (const auto& d : doors)
    if (d.deck == id) zones.push_back({d.name, d.min, d.max, d.outline});
  return assemble_deck(id, floor_z, NavMesh::build(mesh, params, zones), doors, field_resolution);
}

DeckGeometry assemble_deck(std::uint16_t id, double floor_z, NavMesh navmesh, const std::vector<Door>& doors,
                           double field_resolution) {
  // The wall field is over the navmesh's polygons, which already keep agent_radius off the walls;
  // containment then keeps people's centres inside them.
  DistanceField walls(navmesh.walkable_polygons(), field_resolution);
  DeckGeometry g{id, floor_z, std::move(navmesh), std::move(walls)};
  for (const auto& d : doors)
    if (d.deck == id && !d.open) {
      g.navmesh.set_door_open(d.name, false);
      if (d.outline.empty()) g.walls.set_blocked(d.min, d.max, true);
      else g.walls.set_blocked(d.outline, true);
    }
  return g;
}

DeckNavigation::DeckNavigation(std::vector<DeckGeometry> decks, Topology topology)
    : decks_(std::move(decks)), topology_(std::move(topology)) {}

const DeckGeometry* DeckNavigation::find(std::uint16_t deck) const {
  for (const auto& d : decks_)
    if (d.id == deck) return &d;
  return nullptr;
}

std::optional<std::vector<Vec2>> DeckNavigation::plan(std::uint16_t deck, const Vec2& from, const Vec2& to) const {
  const DeckGeometry* d = find(deck);
  if (!d) return std::nullopt;
  const auto path = d->navmesh.find_path(Vec3(from.x(), from.y(), d->floor_z), Vec3(to.x(), to.y(), d->floor_z));
  if (!path) return std::nullopt;
  std::vector<Vec2> corners;
  corners.reserve(path->size() + 1);
  corners.push_back(from);
  for (const Vec3& c : *path) {
    const Vec2 p(c.x(), c.y());
    if ((p - corners.back()).norm() > 1e-6) corners.push_back(p);
  }
  if ((corners.back() - to).norm() > 1e-6) corners.push_back(to);
  if (corners.size() < 2) corners.push_back(to);
  return corners;
}

namespace {
constexpr double kUnreachable = std::numeric_limits<double>::infinity();

double corners_length(const std::vector<Vec2>& corners) {
  double l = 0.0;
  for (std::size_t k = 1; k < corners.size(); ++k) l += (corners[k] - corners[k - 1]).norm();
  return l;
}
}  // namespace

std::uint16_t DeckNavigation::end_deck(std::size_t end) const {
  const Stair& s = topology_.stairs[end / 2];
  return end % 2 ? s.upper_deck : s.lower_deck;
}

const Vec2& DeckNavigation::end_at(std::size_t end) const {
  const Stair& s = topology_.stairs[end / 2];
  return end % 2 ? s.upper : s.lower;
}

double DeckNavigation::walk_between(std::size_t a, std::size_t b) const {
  const auto key = std::minmax(a, b);
  {
    std::lock_guard lock(cache_mutex_);
    if (auto it = walks_.find(key); it != walks_.end()) return it->second;
  }
  const auto route = plan(end_deck(a), end_at(a), end_at(b));
  const double l = route ? corners_length(*route) : kUnreachable;
  std::lock_guard lock(cache_mutex_);
  walks_[key] = l;
  return l;
}

std::vector<double> DeckNavigation::lengths_to_goal(std::uint16_t goal_deck, const Vec2& goal) const {
  const auto key = std::make_tuple(goal_deck, goal.x(), goal.y());
  {
    std::lock_guard lock(cache_mutex_);
    if (auto it = to_goal_.find(key); it != to_goal_.end()) return it->second;
  }
  // Bellman-Ford over the landings (a few dozen): from a landing, either walk to the goal on its
  // deck, or walk to a landing of another stair on that deck, take it, and go on from its far end.
  const std::size_t ends = 2 * topology_.stairs.size();
  std::vector<double> to_goal(ends, kUnreachable);
  for (std::size_t e = 0; e < ends; ++e)
    if (end_deck(e) == goal_deck)
      if (const auto route = plan(goal_deck, end_at(e), goal)) to_goal[e] = corners_length(*route);
  for (std::size_t pass = 0; pass < ends; ++pass) {
    bool changed = false;
    for (std::size_t e = 0; e < ends; ++e)
      for (std::size_t g = 0; g < ends; ++g) {
        if (end_deck(g) != end_deck(e) || to_goal[g ^ 1] == kUnreachable) continue;
        const double walk = g == e ? 0.0 : walk_between(e, g);
        const double l = walk + topology_.stairs[g / 2].length + to_goal[g ^ 1];
        if (l < to_goal[e]) {
          to_goal[e] = l;
          changed = true;
        }
      }
    if (!changed) break;
  }
  std::lock_guard lock(cache_mutex_);
  to_goal_[key] = to_goal;
  return to_goal;
}

std::optional<crowd::RouteLeg> DeckNavigation::plan_leg(std::uint16_t deck, const Vec2& from, std::uint16_t goal_deck,
                                                        const Vec2& goal) const {
  auto best = best_leg(deck, from, goal_deck, goal);
  if (!best) return std::nullopt;
  return std::move(best->first);
}

std::optional<double> DeckNavigation::route_length(std::uint16_t deck, const Vec2& from, std::uint16_t goal_deck,
                                                   const Vec2& goal) const {
  const auto best = best_leg(deck, from, goal_deck, goal);
  if (!best) return std::nullopt;
  return best->second;
}

std::optional<std::pair<crowd::RouteLeg, double>> DeckNavigation::best_leg(std::uint16_t deck, const Vec2& from,
                                                                           std::uint16_t goal_deck, const Vec2& goal) const {
  if (deck == goal_deck) {
    auto leg = crowd::Navigation::plan_leg(deck, from, goal_deck, goal);
    if (!leg) return std::nullopt;
    const double l = corners_length(leg->corners);
    return std::pair{std::move(*leg), l};
  }
  const std::vector<double> to_goal = lengths_to_goal(goal_deck, goal);
  std::optional<std::pair<crowd::RouteLeg, double>> best;
  for (std::size_t g = 0; g < to_goal.size(); ++g) {
    if (end_deck(g) != deck || to_goal[g ^ 1] == kUnreachable) continue;
    auto to_landing = plan(deck, from, end_at(g));
    if (!to_landing) continue;
    const double l = corners_length(*to_landing) + topology_.stairs[g / 2].length + to_goal[g ^ 1];
    if (!best || l < best->second)  // ties: the lower stair index (deterministic)
      best = std::pair{crowd::RouteLeg{std::move(*to_landing), static_cast<std::int32_t>(g / 2)}, l};
  }
  return best;
}

std::optional<crowd::StairWalk> DeckNavigation::walk_stair(std::int32_t stair, std::uint16_t from_deck) const {
  if (stair < 0 || static_cast<std::size_t>(stair) >= topology_.stairs.size()) return std::nullopt;
  const Stair& s = topology_.stairs[static_cast<std::size_t>(stair)];
  if (from_deck == s.lower_deck) return crowd::StairWalk{s.upper_deck, s.lower, s.upper, s.length, true, s.width};
  if (from_deck == s.upper_deck) return crowd::StairWalk{s.lower_deck, s.upper, s.lower, s.length, false, s.width};
  return std::nullopt;
}

const DistanceField* DeckNavigation::walls(std::uint16_t deck) const {
  const DeckGeometry* d = find(deck);
  return d ? &d->walls : nullptr;
}

bool DeckNavigation::set_door_open(const std::string& name, bool open) {
  for (auto& door : topology_.doors) {
    if (door.name != name) continue;
    if (door.open == open) return false;
    door.open = open;
    {
      std::lock_guard lock(cache_mutex_);
      walks_.clear();
      to_goal_.clear();
    }
    for (auto& d : decks_)
      if (d.id == door.deck) {
        d.navmesh.set_door_open(name, open);
        if (door.outline.empty()) d.walls.set_blocked(door.min, door.max, !open);
        else d.walls.set_blocked(door.outline, !open);
      }
    return true;
  }
  throw std::invalid_argument("no door named '" + name + "'");
}

void DeckNavigation::set_door_avoided(const std::string& name, bool avoided) {
  for (const auto& door : topology_.doors) {
    if (door.name != name) continue;
    {
      std::lock_guard lock(cache_mutex_);
      walks_.clear();
      to_goal_.clear();
    }
    for (auto& d : decks_)
      if (d.id == door.deck) d.navmesh.set_door_avoided(name, avoided);
    return;
  }
  throw std::invalid_argument("no door named '" + name + "'");
}

bool DeckNavigation::walkable(std::uint16_t deck, const Vec2& p, double tolerance) const {
  const DeckGeometry* d = find(deck);
  return d && d->navmesh.on_mesh(Vec3(p.x(), p.y(), d->floor_z), tolerance);
}

}  // namespace velos::nav
