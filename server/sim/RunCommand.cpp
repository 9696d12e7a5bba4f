#include "server/sim/RunCommand.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/analysis/HazardStats.hpp"
#include "common/analysis/RunRecord.hpp"
#include "common/scene/ScenarioRun.hpp"
#include "common/scene/SceneLoader.hpp"
#include "server/recorder/TrajectoryDb.hpp"

namespace velos::server {

namespace fs = std::filesystem;

int run_once(const RunOptions& o) {
  const scene::Scene sc = scene::load_scene(o.scene, o.case_name, o.overrides);
  const scene::World world = scene::build_world(sc);
  const std::uint64_t seed = o.seed_given ? o.seed : sc.seed;
  scene::Run run = scene::make_run(sc, world, seed, o.threads);

  fs::create_directories(o.out);
  nlohmann::json overrides = o.overrides;
  TrajectoryDb db(o.out / "trajectories.sqlite",
                  {{"scene", sc.name}, {"scene_file", fs::absolute(sc.file).string()}, {"overrides", overrides.dump()}, {"case", sc.case_name}, {"seed", std::to_string(seed)}, {"dt_s", std::to_string(sc.dt)},
                   {"sample_interval_s", std::to_string(sc.sample_interval)}, {"motion_offset_s", std::to_string(run.motion_offset)}});
  db.write_agents(run.sim.crowd(), run.group_names);
  analysis::RunObserver observer(sc);
  const auto every = static_cast<std::uint64_t>(std::max(1.0, std::round(sc.sample_interval / sc.dt)));
  db.write_sample(run.sim);
  const auto t0 = std::chrono::steady_clock::now();
  scene::run_to_end(sc, run, [&](const crowd::Simulation& sim) {
    observer.observe(sim);
    db.write_events(sim);
    if (sim.tick() % every == 0) db.write_sample(sim);
  });
  db.write_sample(run.sim);
  db.close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const analysis::RunRecord rec = observer.finish(run.sim, run.group_names, seed, run.motion_offset, run.hazards.get());
  const auto stats = analysis::travel_time_stats(rec.arrivals);

  {
    std::ofstream f(o.out / "arrivals.csv", std::ios::binary);
    analysis::write_arrivals_csv(f, rec.arrivals);
    if (!f) throw std::runtime_error("cannot write " + (o.out / "arrivals.csv").string());
  }
  std::uint64_t miis = 0;
  double lost = 0.0;
  for (const auto& a : rec.arrivals) {
    miis += a.mii_count;
    lost += a.time_lost;
  }
  const double agent_steps = static_cast<double>(run.sim.crowd().size()) * static_cast<double>(run.sim.tick());
  nlohmann::ordered_json j;
  j["scene"] = sc.name;
  j["case"] = sc.case_name;
  j["seed"] = seed;
  j["dt_s"] = sc.dt;
  j["motion_offset_s"] = run.motion_offset;
  j["ticks"] = run.sim.tick();
  j["sim_time_s"] = run.sim.time();
  j["agents"] = stats.agents;
  j["arrived"] = stats.arrived;
  j["total_travel_time_s"] = stats.last_arrival;
  j["travel_time_s"] = {{"mean", stats.mean}, {"p50", stats.p50}, {"p95", stats.p95}, {"max", stats.max}};
  j["mii_count"] = miis;
  j["time_lost_s"] = lost;
  if (run.hazards) {  // what each row of the hazard time table did (docs/hazards.md)
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& h : run.hazards->log())
      rows.push_back({{"t_s", h.t}, {"zone", h.zone}, {"state", hazard::to_string(h.state)}, {"speed_factor", h.speed_factor},
                      {"inside", h.inside}, {"rerouted", h.rerouted}, {"cut_off", h.cut_off}});
    j["hazards"] = rows;
    const analysis::RunHazardCounts persons = analysis::hazard_counts(rec);
    j["hazard_persons"] = {{"rerouted", persons.rerouted}, {"cut_off", persons.cut_off}, {"cut_off_not_arrived", persons.cut_off_not_arrived}};
    j["hazard_time_lost_s"] = persons.time_lost;
  }
  // Wall time is the one field that differs between identical runs; the per-agent results
  // (arrivals.csv) stay bit-identical.
  j["wall_s"] = wall;
  j["agent_steps_per_s"] = wall > 0 ? agent_steps / wall : 0.0;
  {
    std::ofstream f(o.out / "summary.json", std::ios::binary);
    f << j.dump(2) << '\n';
  }
  std::printf("velos-sim: %s%s%s seed %llu: %zu/%zu arrived, last at %.2f s; %llu MIIs (simulated %.2f s in %.3f s wall)\n",
              sc.name.c_str(), sc.case_name.empty() ? "" : " case ", sc.case_name.c_str(), static_cast<unsigned long long>(seed),
              stats.arrived, stats.agents, stats.last_arrival, static_cast<unsigned long long>(miis), run.sim.time(), wall);
  if (run.hazards)
    for (const auto& h : run.hazards->log())
      std::printf("velos-sim: at %.2f s zone %s %s: %zu inside, %zu rerouted, %zu cut off\n", h.t, h.zone.c_str(),
                  hazard::to_string(h.state), h.inside, h.rerouted, h.cut_off);
  std::printf("velos-sim: wrote %s, %s and %s\n", (o.out / "arrivals.csv").c_str(), (o.out / "trajectories.sqlite").c_str(),
              (o.out / "summary.json").c_str());
  return 0;
}

}  // namespace velos::server
