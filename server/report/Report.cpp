#include "server/report/Report.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/math/Random.hpp"
#include "server/report/Gnuplot.hpp"
#include "server/report/HazardReport.hpp"
#include "server/report/HtmlEscape.hpp"
#include "server/report/ReportPictures.hpp"
#include "server/sim/RunCommand.hpp"

namespace velos::server {

namespace fs = std::filesystem;

namespace {

// The IMO advanced method's performance standard (MSC.1/Circ.1533; docs/imo.md):
// 1.25 T + 2/3 (E + L) <= n, with E + L = 30 min unless known from trials, n = 60 min for ro-ro
// passenger ships.
constexpr double kEmbarkLaunchS = 30.0 * 60.0;
constexpr double kAllowedS = 60.0 * 60.0;
constexpr std::size_t kImoMinRuns = 50;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw std::runtime_error(p.string() + ": cannot be read (run velos-sim batch into this folder first)");
  return nlohmann::json::parse(f);
}


}  // namespace

int write_report(const fs::path& dir, const ReportOptions& options) {
  const nlohmann::json batch = read_json(dir / "batch.json");
  if (batch.contains("shard")) throw std::runtime_error(dir.string() + " is one shard of a batch: merge the shards (velos-sim merge) and report on the merge");
  const nlohmann::json summary = read_json(dir / "summary.json");
  std::vector<std::string> cases;
  for (const auto& c : batch["cases"]) cases.push_back(c.get<std::string>().empty() ? "base" : c.get<std::string>());
  const fs::path out = dir / "report";
  fs::create_directories(out);
  auto data = [&](const std::string& c, const char* file) { return "'" + (dir / c / file).string() + "'"; };
  auto each_case = [&](const std::function<std::string(const std::string&)>& one) {
    std::string s;
    for (std::size_t k = 0; k < cases.size(); ++k) s += (k ? ", " : "") + one(cases[k]);
    return s;
  };

  plot(out, "arrival_curves",
       "set title \"Average cumulative arrival (the paper's Fig. 3)\"\nset xlabel 'time (s)'\nset ylabel 'arrived fraction'\n"
       "set yrange [0:1.02]\nset key right bottom\nplot " +
           each_case([&](const std::string& c) { return data(c, "arrival_curve.csv") + " using 1:2 with lines lw 2 title '" + c + "'"; }) + "\n");
  plot(out, "total_time_histogram",
       "set title 'Total travel time of a run (last arrival): distribution over the runs'\nset xlabel 'total travel time (s)'\n"
       "set ylabel 'runs'\nset style fill transparent solid 0.4\nbw = 2.0\nbin(x) = bw * floor(x / bw) + bw / 2\nplot " +
           each_case([&](const std::string& c) { return data(c, "total_times.csv") + " using (bin($2)):(1) smooth frequency with boxes title '" + c + "'"; }) + "\n");
  plot(out, "travel_time_histogram",
       "set title 'Travel time of each person (all runs)'\nset xlabel 'travel time (s)'\nset ylabel 'persons'\n"
       "set style fill transparent solid 0.4\nbw = 2.0\nbin(x) = bw * floor(x / bw) + bw / 2\nplot " +
           each_case([&](const std::string& c) { return data(c, "travel_times.csv") + " using (bin($1)):(1) smooth frequency with boxes title '" + c + "'"; }) + "\n");
  plot(out, "mii_over_time",
       "set title 'Motion-induced interruptions over time (mean per run, 5 s bins)'\nset xlabel 'time (s)'\nset ylabel 'MIIs per run'\nplot " +
           each_case([&](const std::string& c) { return data(c, "mii_over_time.csv") + " using 1:2 with steps lw 2 title '" + c + "'"; }) + "\n");
  // Densities: one line per case and measurement area.
  std::set<std::string> areas;
  for (const auto& c : cases) {
    std::ifstream f(dir / c / "density.csv");
    std::string line;
    std::getline(f, line);
    while (std::getline(f, line)) areas.insert(line.substr(0, line.find(',')));
  }
  if (!areas.empty()) {
    std::string lines;
    for (const auto& c : cases)
      for (const auto& a : areas)
        lines += std::string(lines.empty() ? "" : ", ") + data(c, "density.csv") + " using ((strcol(1) eq '" + a +
                 "') ? $2 : NaN):3 with lines lw 2 title '" + c + ": " + a + "'";
    plot(out, "density", "set title 'Density in the measurement areas (mean over runs)'\nset xlabel 'time (s)'\nset ylabel 'persons per m^2'\nplot " + lines + "\n");
  }
  // Pictures and maps of an earlier report of this folder go: a report shows only what it made.
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    for (const char* made : {"still_", "heat_", "run_", "hazard_map_", "loss_map_"})
      if (n.rfind(made, 0) == 0) fs::remove(e.path());
  }
  // Maps: where people lost time to the ship's motion, and where the MIIs happened.
  std::vector<std::string> maps;
  for (const auto& c : cases) {
    if (fs::file_size(dir / c / "loss_map.csv") < 40) continue;  // header only: nothing lost
    plot(out, "loss_map_" + c,
         "set title \"Case " + c + ": where people lost time to the ship's motion, and the MIIs\"\nset xlabel 'x (m, forward)'\n"
         "set ylabel 'y (m, to port)'\nset size ratio -1\nset cblabel 's lost per run in each 1 m cell'\nset palette defined (0 '#fff5eb', 1 '#fd8d3c', 2 '#7f2704')\n" +
             gnuplot_zone_objects(read_reported_zones(dir / c)) + "plot " + data(c, "loss_map.csv") + " using ($2+0.5):($3+0.5):4 with points pt 5 ps 1.2 lc palette title 'time lost', " +
             data(c, "mii_map.csv") + " using ($2+0.5):($3+0.5):($4>0?0.6+sqrt($4):0) with points pt 6 ps variable lc rgb 'black' title 'MIIs'\n");
    maps.push_back(c);
  }
  const std::vector<std::string> hazard_maps = plot_hazard_maps(dir, out, cases);

  // Pictures of one run per case: the batch's first (the same people in every case), run again
  // from the scene the batch names; or the session's recording.
  std::map<std::string, CasePictures> pictures;
  std::string pictures_note;
  if (options.pictures) {
    const std::string recording = batch.value("session_recording", std::string());
    const std::string scene_file = batch.value("scene_file", std::string());
    if (recording.empty() && scene_file.empty()) pictures_note = "This batch does not name its scene file (made before VELOS kept it): no pictures.";
    try {
      for (const auto& c : cases) {
        if (!pictures_note.empty()) break;
        fs::path source = recording;
        if (recording.empty()) {
          RunOptions ro;
          ro.scene = scene_file;
          ro.case_name = c == "base" ? "" : c;
          ro.seed = derive_seed(batch["base_seed"].get<std::uint64_t>(), 0);
          ro.seed_given = true;
          for (const auto& o : batch.value("overrides", nlohmann::json::array())) ro.overrides.push_back(o.get<std::string>());
          ro.out = out / "runs" / c;
          if (run_once(ro) != 0) throw std::runtime_error("the run of case " + c + " for its pictures failed");
          source = ro.out / "trajectories.sqlite";
        }
        pictures[c] = draw_case_pictures(source, dir / c, out, c, options.video);
        std::printf("velos-sim report: pictures of case %s in %s\n", c.c_str(), out.c_str());
      }
    } catch (const std::exception& e) {
      // The figures and tables stand without the pictures (a batch moved away from its scene
      // file, no ffmpeg): the report says why and is written all the same.
      pictures.clear();
      pictures_note = std::string("No pictures: ") + e.what();
      std::fprintf(stderr, "velos-sim report: no pictures: %s\n", e.what());
    }
  }

  // The HTML report, self-contained but for the pictures and videos beside it: the SVGs inline.
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset='utf-8'><title>VELOS report: " << html_escape(batch["scene"].get<std::string>())
    << "</title><style>body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}table{border-collapse:collapse}"
       "td,th{border:1px solid #bbb;padding:4px 8px;text-align:right}th{background:#eee}.bad{color:#a00}.good{color:#070}</style></head><body>";
  h << "<h1>VELOS report: " << html_escape(batch["scene"].get<std::string>()) << "</h1><p>" << batch["runs_per_case"] << " runs per case, base seed "
    << batch["base_seed"] << ". Figures from the batch folder's summary files; how each is computed: docs/outputs.md.</p>";
  h << "<h2>Travel times</h2><table><tr><th>case</th><th>runs</th><th>total travel time mean (s)</th><th>p50</th><th>p95</th><th>max</th>"
       "<th>vs still</th><th>10-90% arrivals (s)</th><th>MIIs per run</th><th>time lost per person (s)</th></tr>";
  double t_max = 0.0;
  bool enough_runs = true;
  for (const auto& c : cases) {
    const auto& j = summary["cases"][c];
    const auto& t = j["total_travel_time_s"];
    t_max = std::max(t_max, t["p95"].get<double>());
    enough_runs = enough_runs && j["runs"].get<std::size_t>() >= kImoMinRuns;
    char row[640];
    std::snprintf(row, sizeof row, "<tr><td>%s</td><td>%zu</td><td>%.1f</td><td>%.1f</td><td>%.1f</td><td>%.1f</td><td>%s</td><td>%.1f</td><td>%.1f</td><td>%.1f</td></tr>",
                  html_escape(c).c_str(), j["runs"].get<std::size_t>(), t["mean"].get<double>(), t["p50"].get<double>(), t["p95"].get<double>(),
                  t["max"].get<double>(), j.contains("total_travel_time_vs_still") ? (std::to_string(j["total_travel_time_vs_still"].get<double>()).substr(0, 4) + "x").c_str() : "-",
                  j["arrival_spread_10_90_s"].get<double>(), j["mii"]["per_run"].get<double>(), j["time_lost_per_agent_s"].get<double>());
    h << row;
  }
  h << "</table>";
  h << hazard_section(summary, cases);
  // Against the reference paper (section 4), for its example.
  if (summary["cases"].contains("still") && summary["cases"].contains("inclination") && summary["cases"].contains("tipping")) {
    const double s = summary["cases"]["still"]["total_travel_time_s"]["mean"];
    const double i = summary["cases"]["inclination"]["total_travel_time_s"]["mean"];
    const double t = summary["cases"]["tipping"]["total_travel_time_s"]["mean"];
    const double si = summary["cases"]["inclination"]["arrival_spread_10_90_s"], st = summary["cases"]["tipping"]["arrival_spread_10_90_s"];
    auto verdict = [](bool ok) { return ok ? "<span class='good'>reproduced</span>" : "<span class='bad'>not reproduced</span>"; };
    char p[1400];
    std::snprintf(p, sizeof p,
                  "<h2>Against the reference paper</h2><p>The paper (section 4, Fig. 3) found still water about 50 s, both sea-state cases "
                  "about 70 s (1.4x), and the tipping case's arrival curve steeper than the inclination case's.</p><ul>"
                  "<li>Still water: %.1f s (40 to 60 s): %s.</li><li>Inclination: %.2fx still (1.2 to 1.6x): %s.</li>"
                  "<li>Tipping: %.2fx still (1.2 to 1.6x): %s.</li><li>Slope: 10-90%% arrivals in %.1f s (tipping) against %.1f s "
                  "(inclination): %s.</li></ul><p>Where a point is not reproduced the model and its inputs are as documented "
                  "(docs/model.md, docs/ship-motion.md); no constant was tuned to match. Measured walking on tilted decks "
                  "(imo-and-mii.md: Bles et al. 2002, up to 35%% slower at static list; 4-14%% slower under way) suggests smaller "
                  "effects than the paper's 40%%.</p>",
                  s, verdict(s >= 40 && s <= 60), i / s, verdict(i / s >= 1.2 && i / s <= 1.6), t / s, verdict(t / s >= 1.2 && t / s <= 1.6),
                  st, si, verdict(st < si));
    h << p;
  }
  // IMO advanced method.
  const double verdict_value = 1.25 * t_max + 2.0 / 3.0 * kEmbarkLaunchS;
  char imo[1600];
  std::snprintf(imo, sizeof imo,
                "<h2>IMO MSC.1/Circ.1533, advanced method</h2><p>Per case t_I = the total travel time exceeded by 5%% of the runs "
                "(p95 above); T = the largest t_I = %.1f s. Performance standard 1.25 T + 2/3 (E + L) &le; n with E + L = 30 min (not "
                "known from trials) and n = 60 min (ro-ro passenger ship): %.1f s &le; %.0f s: <b class='%s'>%s</b>. Runs per case: at "
                "least %zu required: <span class='%s'>%s</span>. This scene models %s, so the verdict is for that part only.</p>",
                t_max, verdict_value, kAllowedS, verdict_value <= kAllowedS ? "good" : "bad", verdict_value <= kAllowedS ? "met" : "not met",
                kImoMinRuns, enough_runs ? "good" : "bad", enough_runs ? "met" : "not met",
                "the travel of its populations (response times as the scene gives them)");
  h << imo;
  if (fs::exists(dir / "imo_simplified.json")) {
    const nlohmann::json sm = read_json(dir / "imo_simplified.json");
    h << "<h2>IMO MSC.1/Circ.1533, simplified method</h2><p>The escape route as the scene describes it (imo_simplified); "
         "flow time N / (Fs Wc), walking time L / S, from the Annex's table of specific flow and speed against initial density.</p>"
         "<table><tr><th>segment</th><th>density (p/m2)</th><th>Fs (p/(m s))</th><th>S (m/s)</th><th>flow time (s)</th><th>walk time (s)</th><th>congestion</th></tr>";
    for (const auto& seg : sm["segments"]) {
      char row[512];
      std::snprintf(row, sizeof row, "<tr><td>%s</td><td>%.2f</td><td>%.2f</td><td>%.2f</td><td>%.1f</td><td>%.1f</td><td>%s</td></tr>",
                    html_escape(seg["name"].get<std::string>()).c_str(), seg["density_p_m2"].get<double>(), seg["specific_flow_p_m_s"].get<double>(),
                    seg["speed_m_s"].get<double>(), seg["flow_time_s"].get<double>(), seg["walk_time_s"].get<double>(),
                    seg["congested"].get<bool>() ? "<span class='bad'>yes</span>" : "no");
      h << row;
    }
    char p2[700];
    std::snprintf(p2, sizeof p2, "</table><p>t_I = %.1f s (the bottleneck's flow time plus the walking times); T = (gamma + delta) t_I = %.1f s; "
                  "1.25 (R + T) + 2/3 (E + L) = %.1f s with R = %.0f s: <b class='%s'>%s</b> (n = 60 min).</p>",
                  sm["t_I_s"].get<double>(), sm["T_s"].get<double>(), sm["total_s"].get<double>(), sm["R_s"].get<double>(),
                  sm["met"].get<bool>() ? "good" : "bad", sm["met"].get<bool>() ? "met" : "not met");
    h << p2;
  }
  auto figure = [&](const std::string& name, const std::string& caption) {
    if (!fs::exists(out / (name + ".svg"))) return;
    std::string svg = slurp(out / (name + ".svg"));
    const auto start = svg.find("<svg");
    h << "<figure>" << (start == std::string::npos ? svg : svg.substr(start)) << "<figcaption>" << html_escape(caption)
      << " (report/" << name << ".png)</figcaption></figure>";
  };
  if (!pictures.empty() || !pictures_note.empty()) {
    h << "<h2>Pictures</h2>";
    if (!pictures_note.empty()) h << "<p>" << html_escape(pictures_note) << "</p>";
    if (!pictures.empty())
      h << "<p>One run of each case (the batch's first: the same people and the same start in the sea record in every case), "
           "rendered off-screen (velos-capture's renderer; colours: docs/capture.md).</p>";
    for (const auto& [c, pic] : pictures) {
      char cap[256];
      std::snprintf(cap, sizeof cap, "Case %s at its peak density: %.2f persons/m2 in %s at t = %.1f s", c.c_str(), pic.peak_density,
                    pic.peak_area.c_str(), pic.peak_t);
      h << "<h3>Case " << html_escape(c) << "</h3><figure><img style='max-width:100%' src='report/" << pic.still << "'><figcaption>" << html_escape(cap)
        << " (report/" << pic.still << ")</figcaption></figure>";
      if (!pic.heat_map.empty())
        h << "<figure><img style='max-width:100%' src='report/" << pic.heat_map << "'><figcaption>Case " << html_escape(c)
          << ": where people lost time to the ship's motion (cells) and where the MIIs happened (rings), per run over the batch, "
             "on the deck's plan (bow up, port to the left) (report/"
          << pic.heat_map << ")</figcaption></figure>";
      if (!pic.video.empty())
        h << "<figure><video controls preload='metadata' style='max-width:100%' src='report/" << pic.video << "'></video><figcaption>Case "
          << html_escape(c) << ": the run as a video (<a href='report/" << pic.video << "'>report/" << pic.video << "</a>)</figcaption></figure>";
    }
  }
  h << "<h2>Figures</h2>";
  figure("arrival_curves", "Average cumulative arrival curves of the cases");
  figure("total_time_histogram", "Total travel time per run");
  figure("travel_time_histogram", "Travel time per person");
  figure("density", "Density over time in each measurement area");
  figure("mii_over_time", "MIIs over time");
  for (const auto& c : maps) figure("loss_map_" + c, "Where people lost time to the ship's motion, and where the MIIs happened: case " + c);
  for (const auto& c : hazard_maps)
    figure("hazard_map_" + c, "Case " + c + ": the hazard zones (red impassable, purple avoided for smoke, orange slowed), the time lost to "
                              "their slowing, where people were rerouted (green) and cut off (black)");
  h << "</body></html>\n";
  std::ofstream f(dir / "report.html", std::ios::binary);
  f << h.str();
  if (!f) throw std::runtime_error("cannot write " + (dir / "report.html").string());
  std::printf("velos-sim report: wrote %s (figures in %s)\n", (dir / "report.html").c_str(), out.c_str());
  return 0;
}

}  // namespace velos::server
