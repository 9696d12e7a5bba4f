#include "common/analysis/RunRecord.hpp"

#include <cmath>

#include "common/nav/Polygon.hpp"

namespace velos::analysis {

RunObserver::RunObserver(const scene::Scene& scene) : sample_interval_(scene.sample_interval) {
  for (const auto& a : scene.topology.areas)
    if (a.kind == nav::AreaKind::Measurement) {
      areas_.push_back({&a, std::abs(nav::polygon_area(a.polygon))});
      record_.densities.push_back({a.name, std::abs(nav::polygon_area(a.polygon)), {}});
    }
}

void RunObserver::observe(const crowd::Simulation& sim) {
  const crowd::Crowd& c = sim.crowd();
  const double dt = sim.dt();
  for (const auto& e : sim.events()) {
    const std::size_t i = sim.slot_of(e.agent);
    const double t = static_cast<double>(e.tick) * dt;
    if (e.kind == crowd::EventKind::MiiStarted) record_.miis.push_back({e.agent, t, c.deck[i], c.position[i]});
    if (e.kind == crowd::EventKind::Rerouted || e.kind == crowd::EventKind::CutOff)
      record_.hazard_events.push_back({e.agent, t, c.deck[i], c.position[i], e.kind == crowd::EventKind::CutOff});
  }
  // Of a walker's speed limit v0 m h (m: the ship's motion's factor, h: the zones'), 1 - m is
  // lost to the motion and m (1 - h) to the hazards: the two add up to 1 - m h.
  const auto& factor = sim.speed_factors();
  const auto& zone = sim.zone_factors();
  for (std::size_t i = 0; i < c.size(); ++i) {
    double lost = 0.0, hazard_lost = 0.0;
    if (c.status[i] == crowd::AgentStatus::Interrupted) lost = dt;
    else if (c.status[i] == crowd::AgentStatus::Moving) {
      const double motion = factor[i] / zone[i];
      lost = dt * (1.0 - motion);
      hazard_lost = dt * (motion - factor[i]);
    }
    const std::tuple<std::uint16_t, int, int> cell{c.deck[i], static_cast<int>(std::floor(c.position[i].x())),
                                                   static_cast<int>(std::floor(c.position[i].y()))};
    if (lost > 0.0) record_.loss[cell] += lost;
    if (hazard_lost > 0.0) record_.hazard_loss[cell] += hazard_lost;
  }
  if (sim.tick() >= next_sample_tick_) {
    for (std::size_t k = 0; k < areas_.size(); ++k) {
      int n = 0;
      for (std::size_t i = 0; i < c.size(); ++i)
        if (c.status[i] != crowd::AgentStatus::Arrived && c.on_stair[i] == crowd::kNoStair && c.deck[i] == areas_[k].area->deck &&
            nav::polygon_contains(areas_[k].area->polygon, c.position[i]))
          ++n;
      record_.densities[k].density.push_back(areas_[k].m2 > 0 ? n / areas_[k].m2 : 0.0);
    }
    next_sample_tick_ += static_cast<std::uint64_t>(std::max(1.0, std::round(sample_interval_ / dt)));
  }
}

RunRecord RunObserver::finish(const crowd::Simulation& sim, const std::vector<std::string>& group_names, std::uint64_t seed,
                              double motion_offset, const scene::HazardPlayer* hazards) {
  if (hazards) record_.hazard_rows = hazards->log();
  record_.seed = seed;
  record_.motion_offset = motion_offset;
  record_.ticks = sim.tick();
  record_.sim_time = sim.time();
  record_.sample_interval = sample_interval_;
  record_.arrivals = collect_arrivals(sim.crowd(), group_names);
  return std::move(record_);
}

}  // namespace velos::analysis
