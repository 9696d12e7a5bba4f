#include "server/report/HazardReport.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "server/report/Gnuplot.hpp"
#include "server/report/HtmlEscape.hpp"

namespace velos::server {

namespace fs = std::filesystem;

std::vector<ReportedZone> read_reported_zones(const fs::path& case_dir) {
  std::vector<ReportedZone> zones;
  std::ifstream f(case_dir / "hazard_zones.csv");
  std::string line;
  std::getline(f, line);
  int line_no = 1;
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) c.push_back(field);
    if (!line.empty() && line.back() == ',') c.emplace_back();
    ++line_no;
    const std::string where = (case_dir / "hazard_zones.csv").string() + ":" + std::to_string(line_no);
    if (c.size() != 9) throw std::runtime_error(where + ": a row of " + std::to_string(c.size()) + " fields, not 9");
    auto number = [&](const std::string& s) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end || !std::isfinite(v)) throw std::runtime_error(where + ": '" + s + "' is not a number");
      return v;
    };
    const double deck = number(c[1]);
    if (deck < 0 || deck > 65535 || deck != std::floor(deck)) throw std::runtime_error(where + ": '" + c[1] + "' is not a deck id");
    ReportedZone z{c[0], static_cast<unsigned>(deck), number(c[2]), number(c[3]), number(c[4]), number(c[5]), c[6], c[7], {}};
    std::stringstream vertices(c[8]);
    std::string vertex;
    while (std::getline(vertices, vertex, ';')) {
      std::stringstream xy(vertex);
      std::string x, y, rest;
      if (!(xy >> x >> y) || (xy >> rest)) throw std::runtime_error(where + ": outline vertex '" + vertex + "' is not 'x y'");
      z.outline.emplace_back(number(x), number(y));
    }
    zones.push_back(std::move(z));
  }
  return zones;
}

const char* zone_colour(const std::string& worst) {
  if (worst == "impassable") return "#d7191c";
  if (worst == "avoided") return "#7b3294";
  if (worst == "slowed") return "#e66101";
  return "#808080";
}

std::string gnuplot_zone_objects(const std::vector<ReportedZone>& zones) {
  std::string s;
  char b[512];
  for (std::size_t k = 0; k < zones.size(); ++k) {
    const ReportedZone& z = zones[k];
    std::string shape;
    if (z.outline.empty()) {
      std::snprintf(b, sizeof b, "rect from %.3f,%.3f to %.3f,%.3f", z.x_min, z.y_min, z.x_max, z.y_max);
      shape = b;
    } else {
      shape = "polygon";
      for (std::size_t v = 0; v <= z.outline.size(); ++v) {  // closed: back to the first vertex
        const auto& p = z.outline[v % z.outline.size()];
        std::snprintf(b, sizeof b, " %s %.3f,%.3f", v ? "to" : "from", p.first, p.second);
        shape += b;
      }
    }
    const std::string colour = zone_colour(z.worst_state);
    s += "set object " + std::to_string(k + 1) + " " + shape + " behind fc rgb '" + colour + "' fs transparent solid 0.15 border lc rgb '" +
         colour + "' lw 2\n";
    std::snprintf(b, sizeof b, "set label %zu '%s (%s)' at %.3f,%.3f center front noenhanced font ',9' tc rgb '%s'\n", k + 1, z.name.c_str(),
                  z.worst_state.c_str(), 0.5 * (z.x_min + z.x_max), z.y_max + 0.6, colour.c_str());
    s += b;
  }
  return s;
}

std::vector<std::string> plot_hazard_maps(const fs::path& dir, const fs::path& out, const std::vector<std::string>& cases) {
  std::vector<std::string> drawn;
  for (const auto& c : cases) {
    const auto zones = read_reported_zones(dir / c);
    if (std::all_of(zones.begin(), zones.end(), [](const ReportedZone& z) { return z.worst_state == "passable"; })) continue;
    // The zones' corners as invisible points: the map's extent when no one was slowed or rerouted.
    std::string corners = "$corners << EOD\nx,y\n";  // a head row: the script reads column heads
    for (const auto& z : zones) corners += std::to_string(z.x_min - 2) + "," + std::to_string(z.y_min - 2) + "\n" + std::to_string(z.x_max + 2) +
                                           "," + std::to_string(z.y_max + 2) + "\n";
    corners += "EOD\n";
    const std::string loss = "'" + (dir / c / "hazard_loss_map.csv").string() + "'";
    const std::string events = "'" + (dir / c / "hazard_event_map.csv").string() + "'";
    plot(out, "hazard_map_" + c,
         "set title \"Case " + c + ": the hazard zones (worst state), time lost to their slowing, who was rerouted and cut off\"\n"
         "set xlabel 'x (m, forward)'\nset ylabel 'y (m, to port)'\nset size ratio -1\nset cblabel 's lost per run in each 1 m cell'\n"
         "set palette defined (0 '#f7fbff', 1 '#6baed6', 2 '#08306b')\nset cbrange [0:*]\n" + gnuplot_zone_objects(zones) + corners +
             "plot $corners using 1:2 with dots lc rgb 'white' notitle, " + loss + " using ($2+0.5):($3+0.5):4 with points pt 5 ps 1.2 lc palette title 'time lost to the zones', " + events +
             " using ($2+0.5):($3+0.5):($4>0?0.6+sqrt($4):0) with points pt 8 ps variable lc rgb '#1a9641' title 'rerouted (per run)', " + events +
             " using ($2+0.5):($3+0.5):($5>0?0.6+sqrt($5):0) with points pt 2 ps variable lc rgb 'black' title 'cut off (per run)'\n");
    drawn.push_back(c);
  }
  return drawn;
}

namespace {

std::string f1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

}  // namespace

std::string hazard_section(const nlohmann::json& summary, const std::vector<std::string>& cases) {
  if (!summary.contains("hazard_baseline")) return {};
  std::ostringstream h;
  const auto& baseline = summary["hazard_baseline"];
  h << "<h2>Hazards</h2><p>Fire, smoke and water as the scene's time tables set them, and the flooding's list (docs/hazards.md). ";
  if (baseline.is_null())
    h << "No case of this batch is free of hazards, so what they cost cannot be shown: add one (the same scene without its time "
         "table and flooding) to the batch.</p>";
  else
    h << "What they cost is each case's travel time against case <b>" << html_escape(baseline.get<std::string>())
      << "</b>, the first case in which no hazard happens: the same people (the same seeds) in the same scene, as far as the "
         "cases differ only in their hazards. Rerouted: sent to a fallback target; cut off: found with no way out to any target "
         "(each person counted once a run).</p>";
  h << "<table><tr><th>case</th><th>zones unavailable from</th><th>rerouted per run (max)</th><th>cut off per run (max)</th>"
       "<th>of them never arrived</th><th>time lost to the zones' slowing per person (s)</th><th>total travel time vs baseline (s)</th>"
       "<th>p95 vs baseline (s)</th></tr>";
  for (const auto& c : cases) {
    const auto& j = summary["cases"][c];
    if (!j.contains("hazards")) continue;
    const auto& hz = j["hazards"];
    std::string when;
    for (const auto& z : hz["zones"])
      if (!z["unavailable_from_s"].is_null())
        when += (when.empty() ? "" : "<br>") + html_escape(z["zone"].get<std::string>()) + " at " + f1(z["unavailable_from_s"].get<double>()) +
                " s (" + z["worst_state"].get<std::string>() + ")";
    if (hz["flooding"].get<bool>()) when += std::string(when.empty() ? "" : "<br>") + "flooding: a list";
    if (when.empty()) when = hz["timeline_rows"].get<std::size_t>() ? "none (slowed only)" : "-";
    std::string cost = "-", p95 = "-";
    if (hz.contains("cost")) {
      const auto& k = hz["cost"];
      char b[96];
      char ratio[32] = "-";
      if (!k["total_travel_time_mean_ratio"].is_null()) std::snprintf(ratio, sizeof ratio, "%.2f", k["total_travel_time_mean_ratio"].get<double>());
      std::snprintf(b, sizeof b, "%s%+.1f (x%s)", k.value("lower_bound", false) ? "at least " : "", k["total_travel_time_mean_s"].get<double>(), ratio);
      cost = b;
      std::snprintf(b, sizeof b, "%+.1f", k["total_travel_time_p95_s"].get<double>());
      p95 = b;
      if (k["runs_all_arrived"].get<std::size_t>() < j["runs"].get<std::size_t>())
        cost += " <span class='bad'>(" + std::to_string(j["runs"].get<std::size_t>() - k["runs_all_arrived"].get<std::size_t>()) +
                " runs with people left aboard)</span>";
    } else if (!baseline.is_null() && baseline.get<std::string>() == c) {
      cost = "baseline";
    }
    h << "<tr><td>" << html_escape(c) << "</td><td style='text-align:left'>" << when << "</td><td>"
      << f1(hz["persons_rerouted_per_run"]["mean"].get<double>()) << " (" << hz["persons_rerouted_per_run"]["max"] << ")</td><td>"
      << f1(hz["persons_cut_off_per_run"]["mean"].get<double>()) << " (" << hz["persons_cut_off_per_run"]["max"] << ")</td><td>"
      << f1(hz["persons_cut_off_not_arrived_per_run"]["mean"].get<double>()) << "</td><td>" << f1(hz["time_lost_per_agent_s"].get<double>())
      << "</td><td>" << cost << "</td><td>" << p95 << "</td></tr>";
  }
  h << "</table>";
  // The rows of each case's time table as the runs applied them.
  for (const auto& c : cases) {
    const auto& j = summary["cases"][c];
    if (!j.contains("hazards") || j["hazards"]["rows"].empty()) continue;
    h << "<h3>Case " << html_escape(c) << ": the time table as applied</h3><table><tr><th>t (s)</th><th>zone</th><th>state</th>"
         "<th>speed factor inside</th><th>runs</th><th>inside then (mean)</th><th>rerouted (mean)</th><th>cut off (mean)</th></tr>";
    for (const auto& r : j["hazards"]["rows"]) {
      std::string state = r["state"].get<std::string>();
      if (r["avoided"].get<bool>()) state += ", avoided";
      char b[96];
      std::snprintf(b, sizeof b, "%.3f", r["speed_factor"].get<double>());
      h << "<tr><td>" << f1(r["t_s"].get<double>()) << "</td><td>" << html_escape(r["zone"].get<std::string>()) << "</td><td>" << state
        << "</td><td>" << b << "</td><td>" << r["runs"] << "</td><td>" << f1(r["inside_mean"].get<double>()) << "</td><td>"
        << f1(r["rerouted_mean"].get<double>()) << "</td><td>" << f1(r["cut_off_mean"].get<double>()) << "</td></tr>";
    }
    h << "</table>";
  }
  return h.str();
}

}  // namespace velos::server
