#include "common/analysis/BatchStats.hpp"

#include <algorithm>
#include <cmath>

namespace velos::analysis {

CaseStats case_stats(const std::vector<RunRecord>& records) {
  CaseStats s;
  s.runs = records.size();
  if (records.empty()) return s;
  s.agents = records.front().arrivals.size();
  s.dt_curve = records.front().sample_interval;
  double lost = 0.0;
  std::size_t agent_count = 0;
  double horizon = 0.0;
  for (const auto& r : records) horizon = std::max(horizon, r.sim_time);
  const auto bins = static_cast<std::size_t>(std::ceil(horizon / s.dt_curve)) + 1;
  s.arrived_fraction.assign(bins, 0.0);
  s.mii_per_bin.assign(static_cast<std::size_t>(std::ceil(horizon / s.mii_bin)) + 1, 0.0);
  const double inv_runs = 1.0 / static_cast<double>(s.runs);

  for (const auto& r : records) {
    const TravelTimeStats t = travel_time_stats(r.arrivals);
    s.total_times.push_back(t.last_arrival);
    s.end_times.push_back(t.arrived == t.agents ? t.last_arrival : std::max(t.last_arrival, r.sim_time));
    if (t.arrived == t.agents) ++s.runs_all_arrived;
    std::vector<double> arrival_times;
    for (const auto& a : r.arrivals) {
      if (a.t_arrival) {
        s.travel_times.push_back(*a.t_arrival - a.t_start);
        arrival_times.push_back(*a.t_arrival);
      }
      s.mii_total += a.mii_count;
      lost += a.time_lost;
      ++agent_count;
    }
    std::sort(arrival_times.begin(), arrival_times.end());
    const double n = static_cast<double>(r.arrivals.size());
    std::size_t k = 0;
    for (std::size_t b = 0; b < bins; ++b) {
      const double tb = static_cast<double>(b) * s.dt_curve;
      while (k < arrival_times.size() && arrival_times[k] <= tb + 1e-9) ++k;
      s.arrived_fraction[b] += (n > 0 ? static_cast<double>(k) / n : 0.0) * inv_runs;
    }
    for (const auto& m : r.miis) {
      s.mii_per_bin[std::min(s.mii_per_bin.size() - 1, static_cast<std::size_t>(m.t / s.mii_bin))] += inv_runs;
      s.miis_per_run[{m.deck, static_cast<int>(std::floor(m.at.x())), static_cast<int>(std::floor(m.at.y()))}] += inv_runs;
    }
    for (const auto& [cell, seconds] : r.loss) s.loss_per_run[cell] += seconds * inv_runs;
  }
  // Densities, sample by sample (runs that ended early count as empty).
  const auto& first = records.front().densities;
  for (std::size_t a = 0; a < first.size(); ++a) {
    s.areas.push_back(first[a].area);
    std::size_t samples = 0;
    for (const auto& r : records) samples = std::max(samples, r.densities[a].density.size());
    std::vector<double> mean(samples, 0.0), max(samples, 0.0);
    for (const auto& r : records)
      for (std::size_t k = 0; k < r.densities[a].density.size(); ++k) {
        mean[k] += r.densities[a].density[k] * inv_runs;
        max[k] = std::max(max[k], r.densities[a].density[k]);
      }
    s.density_mean.push_back(std::move(mean));
    s.density_max.push_back(std::move(max));
  }
  s.total_mean = 0.0;
  for (double t : s.total_times) s.total_mean += t * inv_runs;
  s.total_p50 = percentile(s.total_times, 0.50);
  s.total_p95 = percentile(s.total_times, 0.95);
  s.total_max = *std::max_element(s.total_times.begin(), s.total_times.end());
  for (double t : s.end_times) s.end_mean += t * inv_runs;
  s.end_p95 = percentile(s.end_times, 0.95);
  if (!s.travel_times.empty()) {
    double sum = 0.0;
    for (double t : s.travel_times) sum += t;
    s.travel_mean = sum / static_cast<double>(s.travel_times.size());
    s.travel_p50 = percentile(s.travel_times, 0.50);
    s.travel_p95 = percentile(s.travel_times, 0.95);
    s.travel_max = *std::max_element(s.travel_times.begin(), s.travel_times.end());
  }
  s.mii_per_run = static_cast<double>(s.mii_total) * inv_runs;
  s.time_lost_per_agent = agent_count ? lost / static_cast<double>(agent_count) : 0.0;
  s.hazards = hazard_case_stats(records);
  return s;
}

}  // namespace velos::analysis
