// One simulation step of a crowd with the standard evacuation mind (Path Following, Separation,
// Containment, Obstacle Avoidance) and tipping coefficients at every agent, in beam seas.
// Prints agent_steps_per_s for 1,000, 10,000 and 100,000 agents, one thread.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "common/crowd/Simulation.hpp"
#include "common/math/Random.hpp"
#include "common/nav/DistanceField.hpp"
#include "common/ship/RaoTable.hpp"
#include "common/ship/SynthesizedMotion.hpp"

using namespace velos;
using namespace velos::crowd;

namespace {

// An open rectangular deck: straight routes, its edges as walls.
class OpenDeck final : public Navigation {
 public:
  OpenDeck(double length, double width)
      : walls_(std::vector<std::vector<Vec2>>{{{0, 0}, {length, 0}, {length, width}, {0, width}}}, 0.25) {}
  std::optional<std::vector<Vec2>> plan(std::uint16_t, const Vec2& from, const Vec2& to) const override {
    return std::vector<Vec2>{from, to};
  }
  const nav::DistanceField* walls(std::uint16_t) const override { return &walls_; }

 private:
  nav::DistanceField walls_;
};

Mind evacuation_mind() {
  Mind m;
  WeightedBehaviour path{BehaviourKind::PathFollowing, 1.0, {}};
  path.params.distance = 2.0;
  path.params.radius = 1.0;
  WeightedBehaviour sep{BehaviourKind::Separation, 0.6, {}};
  sep.params.radius = 0.8;
  WeightedBehaviour contain{BehaviourKind::Containment, 1.0, {}};
  contain.params.radius = 0.5;
  WeightedBehaviour avoid{BehaviourKind::ObstacleAvoidance, 0.5, {}};
  avoid.params.distance = 1.5;
  avoid.params.radius = 0.6;
  m.behaviours = {path, sep, contain, avoid};
  return m;
}

std::shared_ptr<ship::MotionSource> beam_seas() {
  static const ship::RaoTable rao = ship::read_rao_csv(VELOS_SOURCE_DIR "/scenes/rao/generic-roro.csv");
  const ship::SpectrumParams sea{ship::SpectrumKind::Jonswap, 4.0, 11.0, 3.3};
  double w0 = 0, w1 = 0;
  ship::default_frequency_range(sea, w0, w1);
  return std::make_shared<ship::SynthesizedMotion>(ship::discretize(sea, 400, w0, w1, 1), rao, 90.0);
}

// A crowd of n, 1 person per 2 m^2, on a deck 4 times as long as it is wide, walking its length.
struct CrowdOnDeck {
  std::unique_ptr<OpenDeck> deck;
  std::unique_ptr<Simulation> sim;
  explicit CrowdOnDeck(std::size_t n, double body_radius = 0.0) {
    const double width = std::sqrt(2.0 * static_cast<double>(n) / 4.0);
    const double length = 4.0 * width;
    deck = std::make_unique<OpenDeck>(length, width);
    SplitMix64 rng(7);
    Crowd crowd;
    for (std::size_t i = 0; i < n; ++i) {
      AgentSpec a;
      a.position = Vec2(rng.uniform(1, length / 2), rng.uniform(1, width - 1));
      a.goal = Vec2(length - 1.0, a.position.y());
      a.deck = 5;
      a.max_speed = rng.uniform(0.6, 1.6);
      a.seed = rng.next();
      crowd.add(a);
    }
    SimulationConfig cfg;
    cfg.dt = 0.05;
    cfg.effects.tipping = true;
    cfg.deck_height[5] = 12.0;
    cfg.body_radius = body_radius;
    sim = std::make_unique<Simulation>(std::move(crowd), std::vector<Mind>{evacuation_mind()}, beam_seas(), cfg,
                                       deck.get());
    for (int k = 0; k < 5; ++k) sim->step();  // plan the routes and get moving
  }
};

void crowd_steps(benchmark::State& state, double body_radius) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto scene = std::make_unique<CrowdOnDeck>(n, body_radius);
  int steps = 0;
  for (auto _ : state) {
    // A fresh crowd every 200 steps (10 s): nobody reaches the far end, so every step has all n
    // agents walking.
    if (++steps % 200 == 0) {
      state.PauseTiming();
      scene = std::make_unique<CrowdOnDeck>(n, body_radius);
      state.ResumeTiming();
    }
    scene->sim->step();
  }
  state.counters["agent_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
void BM_CrowdStep(benchmark::State& state) { crowd_steps(state, 0.0); }
BENCHMARK(BM_CrowdStep)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The same with body exclusion (0.2 m discs, 3 passes), as the scenes run by default.
void BM_CrowdStepWithBodies(benchmark::State& state) { crowd_steps(state, 0.2); }
BENCHMARK(BM_CrowdStepWithBodies)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
