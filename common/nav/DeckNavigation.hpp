#pragma once
/// The crowd's Navigation over real decks: a Recast/Detour navigation mesh and a wall distance
/// field per deck, with the doors of the topology opening and closing both.
#include <map>
#include <optional>
#include <string>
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
  /// Across decks: of the stairs from this deck, the one that minimises the route length to its
  /// landing, plus the stair, plus the route from its other landing to the goal (when that is the
  /// goal's deck; otherwise the straight distance, a lower bound). One stair at a time: the agent
  /// plans again when it steps off.
  [[nodiscard]] std::optional<crowd::RouteLeg> plan_leg(std::uint16_t deck, const Vec2& from, std::uint16_t goal_deck,
                                                        const Vec2& goal) const override;
  [[nodiscard]] std::optional<crowd::StairWalk> walk_stair(std::int32_t stair, std::uint16_t from_deck) const override;

  /// Opens or closes a door of the topology: routes avoid a closed door and its doorway becomes
  /// a wall. Returns false if it already was so. Throws std::invalid_argument for an unknown door.
  /// The simulation must then be told (Simulation::topology_changed) so that agents replan.
  bool set_door_open(const std::string& name, bool open);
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
  std::vector<DeckGeometry> decks_;
  Topology topology_;
};

}  // namespace velos::nav
