// One simulation step of a crowd with the standard evacuation mind (Path Following, Separation,
// Containment, Obstacle Avoidance) and tipping coefficients at every agent, in beam seas.
// Prints agent_steps_per_s for 1,000, 10,000 and 100,000 agents, one thread.
#include <benchmark/benchmark.h>

#include <memory>

#include "tests/bench/BenchCrowd.hpp"

using namespace velos;
using namespace velos::crowd;

namespace {

using bench::CrowdOnDeck;

void crowd_steps(benchmark::State& state, bool as_scenes) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto scene = std::make_unique<CrowdOnDeck>(n, 0.05, 1, as_scenes);
  int steps = 0;
  for (auto _ : state) {
    // A fresh crowd every 200 steps (10 s): nobody reaches the far end, so every step has all n
    // agents walking.
    if (++steps % 200 == 0) {
      state.PauseTiming();
      scene = std::make_unique<CrowdOnDeck>(n, 0.05, 1, as_scenes);
      state.ResumeTiming();
    }
    scene->sim->step();
  }
  state.counters["agent_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}
void BM_CrowdStep(benchmark::State& state) { crowd_steps(state, false); }
BENCHMARK(BM_CrowdStep)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The same as the scenes run by default: body exclusion (0.2 m discs, 3 passes) and the
// speed-density relation.
void BM_CrowdStepAsScenes(benchmark::State& state) { crowd_steps(state, true); }
BENCHMARK(BM_CrowdStepAsScenes)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
