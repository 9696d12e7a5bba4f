#include "common/scene/ScenarioRun.hpp"

#include <memory>

#include "common/math/Random.hpp"
#include "common/ship/MeanInclination.hpp"
#include "common/ship/ShiftedMotion.hpp"

namespace velos::scene {

std::shared_ptr<const ship::MotionSource> run_motion(const Scene& scene, const World& world, double offset) {
  std::shared_ptr<const ship::MotionSource> motion =
      world.motion ? std::shared_ptr<const ship::MotionSource>(std::make_shared<ship::ShiftedMotion>(world.motion, offset))
                   : std::make_shared<ship::StillWater>();
  if (!scene.hazards.flooding.empty()) motion = std::make_shared<ship::MeanInclination>(motion, scene.hazards.heel, scene.hazards.trim);
  return motion;
}

Run make_run(const Scene& scene, const World& world, std::uint64_t seed, unsigned threads) {
  PopulatedCrowd pop = populate(scene, world, seed);
  crowd::SimulationConfig config;
  config.dt = scene.dt;
  config.threads = threads;
  config.effects = scene.motion.effects;
  config.body_radius = scene.body_radius;
  config.speed_density.enabled = scene.speed_density;
  config.stair_flow_limit = scene.stair_flow;
  for (const auto& d : scene.geometry.decks) config.deck_height[d.id] = d.z;
  // Each run starts at its own time of the sea-state record (drawn from its seed), so that runs
  // differ in the sea they meet as well as in their people.
  SplitMix64 rng(derive_seed(seed, 0xC0FFEE));
  const double offset = world.latest_start > 0.0 ? rng.uniform(0.0, world.latest_start) : 0.0;
  std::shared_ptr<const ship::MotionSource> motion = run_motion(scene, world, offset);
  auto hazards = scene.hazards.zones.empty() ? nullptr : std::make_unique<HazardPlayer>(scene, world.navigation.get(), pop.group_names);
  return Run{crowd::Simulation(std::move(pop.crowd), std::move(pop.minds), std::move(motion), config, world.navigation.get()),
             std::move(pop.group_names), offset, std::move(hazards)};
}

bool run_finished(const Scene& scene, const crowd::Simulation& sim) {
  return sim.all_arrived() || sim.time() >= scene.duration - 0.5 * sim.dt();
}

void run_to_end(const Scene& scene, Run& run, const std::function<void(const crowd::Simulation&)>& on_tick) {
  while (!run_finished(scene, run.sim)) {
    run.step();
    if (on_tick) on_tick(run.sim);
  }
}

}  // namespace velos::scene
