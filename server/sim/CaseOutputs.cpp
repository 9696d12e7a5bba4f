#include "server/sim/CaseOutputs.hpp"

#include <cstdio>
#include <algorithm>
#include <fstream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/analysis/BatchStats.hpp"
#include "server/sim/CaseHazards.hpp"
#include "server/sim/RunRecordFiles.hpp"

namespace velos::server {

namespace fs = std::filesystem;

namespace {

std::string f6(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6f", v);
  return b;
}

double r6(double v) { return std::stod(f6(v)); }  // JSON figures to the microsecond, stable in print

std::ofstream out_file(const fs::path& p, const char* header) {
  std::ofstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << header << '\n';
  return f;
}

std::string case_dir_name(const std::string& c) { return c.empty() ? "base" : c; }

std::string cell_key(const std::tuple<std::uint16_t, int, int>& cell) {
  return std::to_string(std::get<0>(cell)) + ',' + std::to_string(std::get<1>(cell)) + ',' + std::to_string(std::get<2>(cell));
}

/// A case's hazard files (hazard_rows.csv, hazard_zones.csv, hazard_runs.csv, hazard_loss_map.csv,
/// hazard_event_map.csv) and its summary's `hazards`; the cost against `baseline` if given.
nlohmann::ordered_json write_hazard_outputs(const fs::path& dir, const CaseHazards& hz, const analysis::CaseStats& s,
                                            const analysis::CaseStats* baseline, const std::string& baseline_name) {
  const analysis::HazardCaseStats& h = s.hazards;
  nlohmann::ordered_json j;
  auto rows = out_file(dir / "hazard_rows.csv", "t_s,zone,state,speed_factor,avoided,runs,inside_mean,rerouted_mean,cut_off_mean");
  j["rows"] = nlohmann::ordered_json::array();
  for (const auto& r : h.rows) {
    rows << f6(r.t) << ',' << r.zone << ',' << hazard::to_string(r.state) << ',' << f6(r.speed_factor) << ',' << (r.avoided ? 1 : 0) << ','
         << r.runs << ',' << f6(r.inside) << ',' << f6(r.rerouted) << ',' << f6(r.cut_off) << '\n';
    j["rows"].push_back({{"t_s", r6(r.t)}, {"zone", r.zone}, {"state", hazard::to_string(r.state)}, {"speed_factor", r6(r.speed_factor)},
                         {"avoided", r.avoided}, {"runs", r.runs}, {"inside_mean", r6(r.inside)}, {"rerouted_mean", r6(r.rerouted)},
                         {"cut_off_mean", r6(r.cut_off)}});
  }
  // Each zone: from when it was unavailable (impassable, or avoided for its smoke), and the worst
  // state it reached, over the runs.
  auto zones = out_file(dir / "hazard_zones.csv", "zone,deck,x_min_m,y_min_m,x_max_m,y_max_m,worst_state,unavailable_from_s,outline_m");
  j["zones"] = nlohmann::ordered_json::array();
  for (const auto& z : hz.zones) {
    static constexpr const char* kWorse[] = {"passable", "slowed", "avoided", "impassable"};
    int worst = 0;
    std::optional<double> unavailable;
    for (const auto& r : h.rows) {
      if (r.zone != z.name) continue;
      const int rank = r.state == hazard::ZoneState::Impassable ? 3 : r.avoided ? 2 : r.state == hazard::ZoneState::Slowed ? 1 : 0;
      worst = std::max(worst, rank);
      if (rank >= 2 && !unavailable) unavailable = r.t;
    }
    zones << z.name << ',' << z.deck << ',' << f6(z.min.x()) << ',' << f6(z.min.y()) << ',' << f6(z.max.x()) << ',' << f6(z.max.y()) << ','
          << kWorse[worst] << ',' << (unavailable ? f6(*unavailable) : "") << ',';
    for (std::size_t k = 0; k < z.outline.size(); ++k) zones << (k ? ";" : "") << f6(z.outline[k].x()) << ' ' << f6(z.outline[k].y());
    zones << '\n';
    j["zones"].push_back({{"zone", z.name}, {"deck", z.deck}, {"worst_state", kWorse[worst]},
                          {"unavailable_from_s", unavailable ? nlohmann::ordered_json(r6(*unavailable)) : nlohmann::ordered_json()}});
  }
  auto runs = out_file(dir / "hazard_runs.csv", "run,rerouted,cut_off,cut_off_not_arrived,hazard_time_lost_s");
  for (std::size_t k = 0; k < h.by_run.size(); ++k)
    runs << k << ',' << h.by_run[k].rerouted << ',' << h.by_run[k].cut_off << ',' << h.by_run[k].cut_off_not_arrived << ','
         << f6(h.by_run[k].time_lost) << '\n';
  auto loss = out_file(dir / "hazard_loss_map.csv", "deck,x_m,y_m,seconds_lost_per_run");
  for (const auto& [cell, v] : h.loss_per_run) loss << cell_key(cell) << ',' << f6(v) << '\n';
  auto events = out_file(dir / "hazard_event_map.csv", "deck,x_m,y_m,rerouted_per_run,cut_off_per_run");
  std::map<std::tuple<std::uint16_t, int, int>, std::pair<double, double>> cells;
  for (const auto& [cell, v] : h.rerouted_per_run) cells[cell].first = v;
  for (const auto& [cell, v] : h.cut_off_per_run) cells[cell].second = v;
  for (const auto& [cell, v] : cells) events << cell_key(cell) << ',' << f6(v.first) << ',' << f6(v.second) << '\n';

  j["persons_rerouted_per_run"] = {{"mean", r6(h.rerouted_mean)}, {"max", h.rerouted_max}};
  j["persons_cut_off_per_run"] = {{"mean", r6(h.cut_off_mean)}, {"max", h.cut_off_max}};
  j["persons_cut_off_not_arrived_per_run"] = {{"mean", r6(h.cut_off_not_arrived_mean)}, {"max", h.cut_off_not_arrived_max}};
  j["time_lost_per_agent_s"] = r6(h.time_lost_per_agent);
  j["timeline_rows"] = hz.timeline_rows;
  j["flooding"] = hz.flooding;
  if (baseline && hz.any()) {
    // On the runs' ends: a run with people left aboard counts its whole duration (a lower bound).
    j["cost"] = {{"against", baseline_name},
                 {"total_travel_time_mean_s", r6(s.end_mean - baseline->end_mean)},
                 {"total_travel_time_mean_ratio",
                  baseline->end_mean > 0 ? nlohmann::ordered_json(r6(s.end_mean / baseline->end_mean)) : nlohmann::ordered_json()},
                 {"total_travel_time_p95_s", r6(s.end_p95 - baseline->end_p95)},
                 {"travel_time_mean_s", r6(s.travel_mean - baseline->travel_mean)},
                 {"lower_bound", s.runs_all_arrived < s.runs || baseline->runs_all_arrived < baseline->runs},
                 {"runs_all_arrived", s.runs_all_arrived},
                 {"baseline_runs_all_arrived", baseline->runs_all_arrived}};
  }
  return j;
}

}  // namespace

void write_case_outputs(const fs::path& out, const std::string& scene, const std::vector<std::string>& cases) {
  nlohmann::ordered_json all;
  all["scene"] = scene;
  struct Case {
    std::string name;
    analysis::CaseStats stats;
    std::optional<CaseHazards> hazards;
  };
  std::vector<Case> loaded;
  for (const auto& c : cases) {
    const std::string name = case_dir_name(c);
    std::vector<analysis::RunRecord> records;
    for (auto& [run, rec] : read_raw_records(out / "raw" / name)) records.push_back(std::move(rec));
    loaded.push_back({name, analysis::case_stats(records), read_case_hazards(out / "raw" / name / "hazards.json")});
  }
  // What hazards cost is measured against the first case in which none happens, if a case has some.
  const Case* baseline = nullptr;
  bool some_hazard = false;
  for (const auto& c : loaded) {
    const bool any = c.hazards && c.hazards->any();
    some_hazard = some_hazard || any;
    if (!any && !baseline) baseline = &c;
  }
  if (some_hazard) all["hazard_baseline"] = baseline ? nlohmann::ordered_json(baseline->name) : nlohmann::ordered_json();
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const std::string& c = cases[ci];
    const std::string& name = loaded[ci].name;
    const analysis::CaseStats& s = loaded[ci].stats;
    const fs::path dir = out / name;
    fs::create_directories(dir);

    auto curve = out_file(dir / "arrival_curve.csv", "t_s,arrived_fraction");
    for (std::size_t k = 0; k < s.arrived_fraction.size(); ++k)
      curve << f6(static_cast<double>(k) * s.dt_curve) << ',' << f6(s.arrived_fraction[k]) << '\n';
    auto totals = out_file(dir / "total_times.csv", "run,total_travel_time_s");
    for (std::size_t k = 0; k < s.total_times.size(); ++k) totals << k << ',' << f6(s.total_times[k]) << '\n';
    auto travel = out_file(dir / "travel_times.csv", "travel_time_s");
    for (double t : s.travel_times) travel << f6(t) << '\n';
    auto dens = out_file(dir / "density.csv", "area,t_s,mean_density_p_m2,max_density_p_m2");
    for (std::size_t a = 0; a < s.areas.size(); ++a)
      for (std::size_t k = 0; k < s.density_mean[a].size(); ++k)
        dens << s.areas[a] << ',' << f6(static_cast<double>(k) * s.dt_curve) << ',' << f6(s.density_mean[a][k]) << ','
             << f6(s.density_max[a][k]) << '\n';
    auto miis = out_file(dir / "mii_over_time.csv", "t_s,miis_per_run");
    for (std::size_t k = 0; k < s.mii_per_bin.size(); ++k) miis << f6(static_cast<double>(k) * s.mii_bin) << ',' << f6(s.mii_per_bin[k]) << '\n';
    auto loss = out_file(dir / "loss_map.csv", "deck,x_m,y_m,seconds_lost_per_run");
    for (const auto& [cell, v] : s.loss_per_run)
      loss << std::get<0>(cell) << ',' << std::get<1>(cell) << ',' << std::get<2>(cell) << ',' << f6(v) << '\n';
    auto map = out_file(dir / "mii_map.csv", "deck,x_m,y_m,miis_per_run");
    for (const auto& [cell, v] : s.miis_per_run)
      map << std::get<0>(cell) << ',' << std::get<1>(cell) << ',' << std::get<2>(cell) << ',' << f6(v) << '\n';

    nlohmann::ordered_json j;
    j["case"] = c;
    j["runs"] = s.runs;
    j["agents_per_run"] = s.agents;
    j["runs_all_arrived"] = s.runs_all_arrived;
    j["total_travel_time_s"] = {{"mean", r6(s.total_mean)}, {"p50", r6(s.total_p50)}, {"p95", r6(s.total_p95)}, {"max", r6(s.total_max)}};
    j["travel_time_s"] = {{"mean", r6(s.travel_mean)}, {"p50", r6(s.travel_p50)}, {"p95", r6(s.travel_p95)}, {"max", r6(s.travel_max)}};
    // The slope of the mean cumulative arrival curve: the time from 10% to 90% arrived.
    double t10 = 0, t90 = 0;
    for (std::size_t k = s.arrived_fraction.size(); k-- > 0;) {
      if (s.arrived_fraction[k] >= 0.1) t10 = static_cast<double>(k) * s.dt_curve;
      if (s.arrived_fraction[k] >= 0.9) t90 = static_cast<double>(k) * s.dt_curve;
    }
    j["arrival_spread_10_90_s"] = r6(t90 - t10);
    j["mii"] = {{"total", s.mii_total}, {"per_run", r6(s.mii_per_run)}};
    j["time_lost_per_agent_s"] = r6(s.time_lost_per_agent);
    if (!loaded[ci].hazards)  // an earlier batch's hazard files in this folder go
      for (const char* f : {"hazard_rows.csv", "hazard_zones.csv", "hazard_runs.csv", "hazard_loss_map.csv", "hazard_event_map.csv"})
        fs::remove(dir / f);
    if (loaded[ci].hazards)
      j["hazards"] = write_hazard_outputs(dir, *loaded[ci].hazards, s, baseline && baseline != &loaded[ci] ? &baseline->stats : nullptr,
                                          baseline ? baseline->name : std::string());
    {
      std::ofstream f(dir / "summary.json", std::ios::binary);
      f << j.dump(2) << '\n';
    }
    all["cases"][name] = j;
  }
  if (all["cases"].contains("still")) {
    const double still = all["cases"]["still"]["total_travel_time_s"]["mean"];
    for (auto& [name, j] : all["cases"].items())
      j["total_travel_time_vs_still"] = still > 0 ? r6(j["total_travel_time_s"]["mean"].get<double>() / still) : 0.0;
  }
  std::ofstream f(out / "summary.json", std::ios::binary);
  f << all.dump(2) << '\n';
}

void print_case_summaries(const fs::path& out, const std::vector<std::string>& cases) {
  std::ifstream f(out / "summary.json");
  nlohmann::json all;
  f >> all;
  for (const auto& c : cases) {
    const auto& j = all["cases"][case_dir_name(c)];
    std::printf("  %-12s total travel time mean %.1f s (p50 %.1f, p95 %.1f, max %.1f)%s; 10-90%% arrivals in %.1f s; MIIs %.1f per run\n",
                case_dir_name(c).c_str(), j["total_travel_time_s"]["mean"].get<double>(), j["total_travel_time_s"]["p50"].get<double>(),
                j["total_travel_time_s"]["p95"].get<double>(), j["total_travel_time_s"]["max"].get<double>(),
                j.contains("total_travel_time_vs_still") ? (", x" + std::to_string(j["total_travel_time_vs_still"].get<double>()).substr(0, 4) + " still").c_str() : "",
                j["arrival_spread_10_90_s"].get<double>(), j["mii"]["per_run"].get<double>());
    if (j.contains("hazards")) {
      const auto& h = j["hazards"];
      std::string cost = "no case without hazards to compare with";
      if (h.contains("cost")) {
        const auto& k = h["cost"];
        char ratio[32] = "-", b[200];
        if (!k["total_travel_time_mean_ratio"].is_null()) std::snprintf(ratio, sizeof ratio, "%.2f", k["total_travel_time_mean_ratio"].get<double>());
        std::snprintf(b, sizeof b, "%s%+.1f s mean total travel time (x%s) against %s", k["lower_bound"].get<bool>() ? "at least " : "",
                      k["total_travel_time_mean_s"].get<double>(), ratio, k["against"].get<std::string>().c_str());
        cost = b;
      } else if (!h["timeline_rows"].get<std::size_t>() && !h["flooding"].get<bool>()) {
        cost = "no hazard happens";
      }
      std::printf("  %-12s hazards: %s; %.1f rerouted, %.1f cut off per run (%.1f never arrived)\n", "", cost.c_str(),
                  h["persons_rerouted_per_run"]["mean"].get<double>(), h["persons_cut_off_per_run"]["mean"].get<double>(),
                  h["persons_cut_off_not_arrived_per_run"]["mean"].get<double>());
    }
  }
}

}  // namespace velos::server
