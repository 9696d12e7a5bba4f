#pragma once
/// The crowd's Navigation over real decks: a Recast/Detour navigation mesh and a wall distance
/// field per deck, with the doors of the topology opening and closing both.
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "common/crowd/Navigation.hpp"
#include "common/nav/DistanceField.hpp"
#include "common/nav/NavMesh.hpp"
#include "common/nav/Topology.hpp"

namespace velos::nav {

struct DeckGeometry {
  std::uint16_t id{0};
  double floor_z{0.0};  ///< m: the height of the deck's floor in its mesh (ship frame)
  NavMesh navmesh;
  DistanceField walls;
};

/// Builds the geometry of one deck from its mesh: the navigation mesh (with the deck's doors
/// marked) and the wall distance field over its walkable polygons (resolution in m).
DeckGeometry build_deck(std::uint16_t id, double floor_z, const TriangleMesh& mesh, const NavMeshParams& params,
                        const std::vector<Door>& doors, double field_resolution = 0.1);

/// A deck as built from its navigation mesh (however it was obtained: built or from a cache): the
/// wall field over the mesh's polygons, and the doors of `doors` that start closed, closed.
DeckGeometry assemble_deck(std::uint16_t id, double floor_z, NavMesh navmesh, const std::vector<Door>& doors,
                           double field_resolution = 0.1);

class DeckNavigation final : public crowd::Navigation {
 public:
  DeckNavigation(std::vector<DeckGeometry> decks, Topology topology);

  [[nodiscard]] std::optional<std::vector<Vec2>> plan(std::uint16_t deck, const Vec2& from,
                                                      const Vec2& to) const override;
  [[nodiscard]] const DistanceField* walls(std::uint16_t deck) const override;
  /// Across decks: the first leg of the shortest route over the decks and stairs, to the landing
  /// of its first stair. Its length is the route to that landing, plus the stairs' lengths, plus
  /// the walks on each deck between one stair's landing and the next (routes on the navigation
  /// mesh), plus the route on the goal's deck to the goal. One stair at a time: the agent plans
  /// again when it steps off.
  [[nodiscard]] std::optional<crowd::RouteLeg> plan_leg(std::uint16_t deck, const Vec2& from, std::uint16_t goal_deck,
                                                        const Vec2& goal) const override;
  /// The length of the route plan_leg() would take from `from` to the goal (m, over decks and
  /// stairs as it says), or nullopt when there is none.
  [[nodiscard]] std::optional<double> route_length(std::uint16_t deck, const Vec2& from, std::uint16_t goal_deck,
                                                   const Vec2& goal) const;
  [[nodiscard]] std::optional<crowd::StairWalk> walk_stair(std::int32_t stair, std::uint16_t from_deck) const override;

  /// Opens or closes a door of the topology: routes avoid a closed door and its doorway becomes
  /// a wall. Returns false if it already was so. Throws std::invalid_argument for an unknown door.
  /// The simulation must then be told (Simulation::topology_changed) so that agents replan.
  bool set_door_open(const std::string& name, bool open);
  /// Marks a door to be avoided (a smoky zone): routes go round it while another way exists
  /// (NavMesh::set_door_avoided). Throws std::invalid_argument for an unknown door. The
  /// simulation must then be told, as for set_door_open.
  void set_door_avoided(const std::string& name, bool avoided);
  [[nodiscard]] const Topology& topology() const { return topology_; }
  /// True if p is on the deck's navigation mesh (within `tolerance` m).
  [[nodiscard]] bool walkable(std::uint16_t deck, const Vec2& p, double tolerance = 0.3) const;
  /// The deck's navigation mesh, or null for an unknown deck.
  [[nodiscard]] const NavMesh* navmesh(std::uint16_t deck) const {
    const DeckGeometry* d = find(deck);
    return d ? &d->navmesh : nullptr;
  }

 private:
  const DeckGeometry* find(std::uint16_t deck) const;
  /// plan_leg()'s leg and the whole route's length.
  [[nodiscard]] std::optional<std::pair<crowd::RouteLeg, double>> best_leg(std::uint16_t deck, const Vec2& from,
                                                                           std::uint16_t goal_deck, const Vec2& goal) const;
  /// A stair's landing: end 2k is stair k's lower landing, 2k + 1 its upper one.
  [[nodiscard]] std::uint16_t end_deck(std::size_t end) const;
  [[nodiscard]] const Vec2& end_at(std::size_t end) const;
  /// The route length between two landings on one deck (infinite if none), kept until a door moves.
  [[nodiscard]] double walk_between(std::size_t a, std::size_t b) const;
  /// For every landing, the length of the shortest way from it to `goal` over decks and stairs
  /// (infinite if none), kept per goal until a door moves.
  [[nodiscard]] std::vector<double> lengths_to_goal(std::uint16_t goal_deck, const Vec2& goal) const;

  std::vector<DeckGeometry> decks_;
  Topology topology_;
  // Caches of route lengths (plan_leg is called for thousands of agents with a few goals).
  mutable std::mutex cache_mutex_;
  mutable std::map<std::pair<std::size_t, std::size_t>, double> walks_;
  mutable std::map<std::tuple<std::uint16_t, double, double>, std::vector<double>> to_goal_;
};

}  // namespace velos::nav
