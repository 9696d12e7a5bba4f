#pragma once
/// Binary glTF 2.0 (GLB) of flat-shaded coloured triangles: how the page gets the decks the
/// capture draws. Coordinates are written as given (the ship frame, z up).
#include <string>
#include <vector>

#include "render/scene/DeckModel.hpp"

namespace velos::gateway {

/// One mesh of triangle list `vertices` (3 per triangle) with POSITION, NORMAL and COLOR_0.
std::string write_glb(const std::vector<render::Vertex>& vertices);

}  // namespace velos::gateway
