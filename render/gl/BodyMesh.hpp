#pragma once
/// A person as the renderer draws one: a capsule of the body's radius to the shoulders and a head
/// above it, standing on z = 0, smooth-shaded, indexed (each vertex shaded once however many
/// triangles share it: llvmpipe shades vertices on one thread, so that is what 10,000 bodies cost).
#include <cstdint>
#include <vector>

#include "render/scene/DeckModel.hpp"

namespace velos::render {

struct IndexedMesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  ///< triangles
};

/// `segments` around (at least 3), `cap_rings` rings in each rounded end.
IndexedMesh body_mesh(double radius, double height, int segments, int cap_rings);

}  // namespace velos::render
