#include "common/analysis/HazardStats.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace velos::analysis {

RunHazardCounts hazard_counts(const RunRecord& run) {
  std::set<std::uint32_t> rerouted, cut_off;
  for (const auto& e : run.hazard_events) (e.cut_off ? cut_off : rerouted).insert(e.agent);
  RunHazardCounts c;
  c.rerouted = rerouted.size();
  c.cut_off = cut_off.size();
  for (const auto& a : run.arrivals)
    if (!a.t_arrival && cut_off.count(a.agent)) ++c.cut_off_not_arrived;
  for (const auto& [cell, s] : run.hazard_loss) c.time_lost += s;
  return c;
}

HazardCaseStats hazard_case_stats(const std::vector<RunRecord>& records) {
  HazardCaseStats s;
  if (records.empty()) return s;
  const double inv_runs = 1.0 / static_cast<double>(records.size());
  std::size_t persons = 0;
  double lost = 0.0;
  for (const auto& r : records) {
    const RunHazardCounts c = hazard_counts(r);
    s.by_run.push_back(c);
    s.rerouted_mean += static_cast<double>(c.rerouted) * inv_runs;
    s.cut_off_mean += static_cast<double>(c.cut_off) * inv_runs;
    s.cut_off_not_arrived_mean += static_cast<double>(c.cut_off_not_arrived) * inv_runs;
    s.rerouted_max = std::max(s.rerouted_max, c.rerouted);
    s.cut_off_max = std::max(s.cut_off_max, c.cut_off);
    s.cut_off_not_arrived_max = std::max(s.cut_off_not_arrived_max, c.cut_off_not_arrived);
    lost += c.time_lost;
    persons += r.arrivals.size();
    for (const auto& [cell, v] : r.hazard_loss) s.loss_per_run[cell] += v * inv_runs;
    for (const auto& e : r.hazard_events) {
      const std::tuple<std::uint16_t, int, int> cell{e.deck, static_cast<int>(std::floor(e.at.x())), static_cast<int>(std::floor(e.at.y()))};
      (e.cut_off ? s.cut_off_per_run : s.rerouted_per_run)[cell] += inv_runs;
    }
    for (const auto& h : r.hazard_rows) {
      auto it = std::find_if(s.rows.begin(), s.rows.end(), [&](const HazardRowStats& x) {
        return x.t == h.t && x.zone == h.zone && x.state == h.state && x.speed_factor == h.speed_factor && x.avoided == h.avoided;
      });
      if (it == s.rows.end()) it = s.rows.insert(s.rows.end(), HazardRowStats{h.t, h.zone, h.state, h.speed_factor, h.avoided, 0, 0, 0, 0});
      ++it->runs;
      it->inside += static_cast<double>(h.inside);
      it->rerouted += static_cast<double>(h.rerouted);
      it->cut_off += static_cast<double>(h.cut_off);
    }
  }
  std::stable_sort(s.rows.begin(), s.rows.end(), [](const HazardRowStats& a, const HazardRowStats& b) { return a.t < b.t; });
  for (auto& row : s.rows) {
    const double n = static_cast<double>(row.runs);
    row.inside /= n;
    row.rerouted /= n;
    row.cut_off /= n;
  }
  s.time_lost_per_agent = persons ? lost / static_cast<double>(persons) : 0.0;
  return s;
}

}  // namespace velos::analysis
