#pragma once
/// What one run leaves for the analysis: arrivals, MIIs with where they happened, where time was
/// lost to the ship's motion, densities in the measurement areas over time, and what its hazards
/// did (docs/hazards.md).
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "common/analysis/Arrivals.hpp"
#include "common/crowd/Simulation.hpp"
#include "common/scene/HazardPlayer.hpp"
#include "common/scene/Scene.hpp"

namespace velos::analysis {

struct MiiEvent {
  std::uint32_t agent{0};
  double t{0.0};  ///< s
  std::uint16_t deck{0};
  Vec2 at{Vec2::Zero()};  ///< m
};

/// Seconds lost to the ship's motion, summed over agents and ticks, in 1 m x 1 m cells of a deck:
/// key (deck, floor(x), floor(y)).
using LossMap = std::map<std::tuple<std::uint16_t, int, int>, double>;

struct DensitySeries {
  std::string area;
  double area_m2{0.0};
  std::vector<double> density;  ///< persons per m^2, one per sample (every sample_interval from 0)
};

/// A person sent to a fallback target by a hazard, or left with no way out, and where.
struct HazardEvent {
  std::uint32_t agent{0};
  double t{0.0};  ///< s
  std::uint16_t deck{0};
  Vec2 at{Vec2::Zero()};  ///< m
  bool cut_off{false};    ///< else rerouted
};

struct RunRecord {
  std::uint64_t seed{0};
  double motion_offset{0.0};
  std::uint64_t ticks{0};
  double sim_time{0.0};
  double sample_interval{0.5};
  std::vector<Arrival> arrivals;
  std::vector<MiiEvent> miis;
  LossMap loss;
  std::vector<DensitySeries> densities;
  // Hazards: the rows applied (in order), who was rerouted or cut off, and the seconds lost to the
  // zones' slowing (smoke, water, a speed factor) in the cells of `loss`, which has the ship's
  // motion's share only.
  std::vector<scene::HazardRecord> hazard_rows;
  std::vector<HazardEvent> hazard_events;
  LossMap hazard_loss;
};

/// Watches a run tick by tick and makes its record.
class RunObserver {
 public:
  explicit RunObserver(const scene::Scene& scene);
  /// After each tick.
  void observe(const crowd::Simulation& sim);
  /// `hazards`: the run's hazard player, if it has one (its log goes into the record).
  RunRecord finish(const crowd::Simulation& sim, const std::vector<std::string>& group_names, std::uint64_t seed,
                   double motion_offset, const scene::HazardPlayer* hazards = nullptr);

 private:
  struct Area {
    const nav::Area* area;
    double m2;
  };
  std::vector<Area> areas_;
  double sample_interval_;
  std::uint64_t next_sample_tick_{0};
  RunRecord record_;
};

}  // namespace velos::analysis
