#pragma once
/// What hazards did over a case's runs (docs/hazards.md): each row of the time table with how many
/// were inside, rerouted and cut off (means over the runs), who was rerouted or cut off per run,
/// where, and the seconds lost to the zones' slowing.
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "common/analysis/RunRecord.hpp"

namespace velos::analysis {

/// Persons of one run (each counted once, however many events they had).
struct RunHazardCounts {
  std::size_t rerouted{0};             ///< sent to a fallback target at least once
  std::size_t cut_off{0};              ///< found with no way out at least once
  std::size_t cut_off_not_arrived{0};  ///< of those, still aboard at the end
  double time_lost{0.0};               ///< s, summed over persons: the zones' slowing
};
RunHazardCounts hazard_counts(const RunRecord& run);

/// A row of the time table as the runs applied it: the same time, zone, state and factor.
struct HazardRowStats {
  double t{0.0};  ///< s
  std::string zone;
  hazard::ZoneState state{hazard::ZoneState::Passable};
  double speed_factor{1.0};
  bool avoided{false};
  std::size_t runs{0};  ///< runs that applied it (all, for a time table inside the runs' length)
  double inside{0}, rerouted{0}, cut_off{0};  ///< means over those runs
};

using CellMap = std::map<std::tuple<std::uint16_t, int, int>, double>;

struct HazardCaseStats {
  std::vector<HazardRowStats> rows;     ///< by time; rows of one time in the order first applied
  std::vector<RunHazardCounts> by_run;  ///< in run order
  double rerouted_mean{0}, cut_off_mean{0}, cut_off_not_arrived_mean{0};
  std::size_t rerouted_max{0}, cut_off_max{0}, cut_off_not_arrived_max{0};
  double time_lost_per_agent{0};        ///< s: the zones' slowing, mean over every person of every run
  CellMap loss_per_run;                 ///< s lost to the zones' slowing per run, by (deck, 1 m cell)
  CellMap rerouted_per_run, cut_off_per_run;  ///< events per run, by (deck, 1 m cell) where they happened
};

/// `records` in run order; a function of them only (one batch or merged shards give the same).
HazardCaseStats hazard_case_stats(const std::vector<RunRecord>& records);

}  // namespace velos::analysis
