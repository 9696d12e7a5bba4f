#pragma once
/// Statistics of a Monte Carlo batch of one case, from its runs' records.
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "common/analysis/HazardStats.hpp"
#include "common/analysis/RunRecord.hpp"

namespace velos::analysis {

struct CaseStats {
  std::size_t runs{0};
  std::size_t agents{0};          ///< per run (the first run's count)
  std::size_t runs_all_arrived{0};
  // Total travel time of a run: its last arrival.
  std::vector<double> total_times;  ///< by run
  double total_mean{0}, total_p50{0}, total_p95{0}, total_max{0};
  // The same, a run with people still aboard taken at its end (the scene's duration) instead of
  // its last arrival: a lower bound of what it would have taken (what hazards cost is measured on it).
  std::vector<double> end_times;  ///< by run
  double end_mean{0}, end_p95{0};
  // Travel times of all agents of all runs.
  double travel_mean{0}, travel_p50{0}, travel_p95{0}, travel_max{0};
  std::vector<double> travel_times;
  // MIIs and time lost to the ship's motion.
  std::uint64_t mii_total{0};
  double mii_per_run{0}, time_lost_per_agent{0};
  // The mean cumulative arrival curve: arrived fraction at t = k * dt_curve.
  double dt_curve{0.5};
  std::vector<double> arrived_fraction;
  // Densities: per measurement area, mean and max over runs at each sample.
  std::vector<std::string> areas;
  std::vector<std::vector<double>> density_mean, density_max;
  // MIIs over time: mean number starting per run in bins of `mii_bin` s.
  double mii_bin{5.0};
  std::vector<double> mii_per_bin;
  // Maps, per run: seconds lost and MIIs, by (deck, 1 m cell).
  std::map<std::tuple<std::uint16_t, int, int>, double> loss_per_run, miis_per_run;
  // What the hazards did (nothing when the case has none).
  HazardCaseStats hazards;
};

/// `records` in run order; the result depends only on them, not on how they were computed (in
/// one batch or several shards).
CaseStats case_stats(const std::vector<RunRecord>& records);

}  // namespace velos::analysis
