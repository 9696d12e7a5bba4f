#pragma once
#include <cstdint>
#include <vector>

#include "common/crowd/Crowd.hpp"
#include "common/crowd/Mind.hpp"
#include "common/scene/Scene.hpp"
#include "common/scene/World.hpp"

namespace velos::scene {

/// A point or an area of the scene: where it is (an area's centre is its vertices' mean).
struct Place {
  std::uint16_t deck{0};
  Vec2 centre{Vec2::Zero()};
  const nav::Area* area{nullptr};  ///< the area, or null for a point
};
/// The place named `name` (a point or an area of a validated scene; std::logic_error if neither).
Place place_of(const Scene& scene, const std::string& name);

/// The agents of one run and the minds they use.
struct PopulatedCrowd {
  crowd::Crowd crowd;
  std::vector<crowd::Mind> minds;
  std::vector<std::string> group_names;  ///< by agent id: its population's name
};

/// The crowd of `scene` for run seed `seed`: each population's agents placed at random (seeded
/// by run seed and population) around its start point or inside its start area, on the walkable
/// deck and at least `min_spacing` m apart; speeds from the demographics table (by share) or the
/// population's range; response times; families (the first member leads, the others follow it
/// with Leader Follow and Cohesion added to their mind) and crew (who lead the population).
/// Deterministic in (scene, seed). Throws InputError if a population does not fit.
PopulatedCrowd populate(const Scene& scene, const World& world, std::uint64_t seed, double min_spacing = 0.5);

}  // namespace velos::scene
