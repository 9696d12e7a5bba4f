#pragma once
/// VELOS's "geometry enriched with topology": what the decks' meshes do not say by themselves.
#include <cstdint>
#include <string>
#include <vector>

#include "common/math/Vec.hpp"

namespace velos::nav {

enum class AreaKind : std::uint8_t { Room, Exit, AssemblyStation, Measurement };

/// A named area of a deck: a room, an exit, an assembly station, or a measurement area for
/// densities.
struct Area {
  std::string name;
  AreaKind kind{AreaKind::Room};
  std::uint16_t deck{0};
  std::vector<Vec2> polygon;  ///< m, ship frame
};

/// A door: a box across a doorway, open or closed at run time; or a hazard zone (a box or a convex
/// polygon, docs/hazards.md), baked into the navigation mesh as a door.
struct Door {
  std::string name;
  std::uint16_t deck{0};
  Vec2 min{Vec2::Zero()}, max{Vec2::Zero()};  ///< m, ship frame; a polygon's bounds
  bool open{true};
  std::vector<Vec2> outline;  ///< a convex polygon (m); empty: the box
};

/// A stair between two decks: walked at the stair speeds of the IMO tables.
struct Stair {
  std::string name;
  std::uint16_t lower_deck{0}, upper_deck{0};
  Vec2 lower{Vec2::Zero()}, upper{Vec2::Zero()};  ///< m, ship frame: the landings
  double length{0.0};  ///< m along the slope
  double width{1.0};   ///< m, clear width
};

struct Topology {
  std::vector<Area> areas;
  std::vector<Door> doors;
  std::vector<Stair> stairs;
};

}  // namespace velos::nav
