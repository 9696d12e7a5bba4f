#pragma once
/// The still geometry of a scene as the renderer draws it, built once: every deck from the same
/// meshes the simulation navigates (through assimp), walls extruded where a mesh is a floor plan,
/// stairs as ramps, a hull under the decks, the sea. Flat-shaded triangles with a colour each.
#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Geometry>

#include "common/nav/Topology.hpp"
#include "common/scene/Scene.hpp"

namespace velos::render {

struct Vertex {
  float position[3];  ///< m
  float normal[3];
  float colour[3];
};

struct DeckModel {
  std::vector<Vertex> ship_triangles;  ///< in the ship frame: decks, walls, stairs, hull
  std::vector<Vertex> sea_triangles;   ///< in the world frame: the sea at z = 0
  Eigen::AlignedBox3d bounds;          ///< m, ship frame: the decks' meshes
  std::map<std::uint16_t, double> deck_z;  ///< floor height of each deck, m
  std::vector<nav::Door> doors;
  std::vector<nav::Stair> stairs;
  double body_radius{0.2};   ///< m
  double body_height{1.75};  ///< m
  /// Decks whose mesh had no wall, so walls were extruded from its outline.
  std::vector<std::uint16_t> extruded_decks;

  /// Height of the floor under a body of `deck` at `at`: the deck's, or along a stair it stands on.
  [[nodiscard]] double floor_z(std::uint16_t deck, const Vec2& at) const;
};

/// Builds the model of `scene`'s geometry and topology. Throws scene::InputError for a mesh that
/// cannot be read (as the simulation would).
DeckModel build_deck_model(const scene::Scene& scene);

}  // namespace velos::render
