#pragma once
/// A run of a scene: built from the scene, its world and a run seed, stepped from t = 0 until
/// everyone has arrived or the scene's duration has passed.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/crowd/Simulation.hpp"
#include "common/scene/HazardPlayer.hpp"
#include "common/scene/Populate.hpp"
#include "common/scene/Scene.hpp"
#include "common/scene/World.hpp"

namespace velos::scene {

struct Run {
  crowd::Simulation sim;
  std::vector<std::string> group_names;  ///< by agent id
  double motion_offset{0.0};             ///< s into the motion record this run starts at
  std::unique_ptr<HazardPlayer> hazards;  ///< the scene's hazard time table, or null if it has no zones

  /// One tick: the hazard rows due by now, then the step.
  void step() {
    if (hazards) hazards->advance(sim);
    sim.step();
  }
};

/// The ship's motion a run of `scene` meets: the world's sea-state record from `offset` s into it
/// (still water without one), under the scene's flooding heel and trim if it has one.
std::shared_ptr<const ship::MotionSource> run_motion(const Scene& scene, const World& world, double offset);

/// The run of `scene` for seed `seed`, ready to step (t = 0). `threads` for its step.
Run make_run(const Scene& scene, const World& world, std::uint64_t seed, unsigned threads = 1);

/// True when a run is over: everyone arrived, or the scene's duration reached.
bool run_finished(const Scene& scene, const crowd::Simulation& sim);

/// Steps `run` to the end of `scene`; `on_tick` (if set) is called after every tick.
void run_to_end(const Scene& scene, Run& run,
                const std::function<void(const crowd::Simulation&)>& on_tick = {});

}  // namespace velos::scene
