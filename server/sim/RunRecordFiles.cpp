#include "server/sim/RunRecordFiles.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace velos::server {

namespace fs = std::filesystem;

namespace {

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::ofstream open_out(const fs::path& p, const char* header) {
  std::ofstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << header << '\n';
  return f;
}

struct Rows {
  fs::path file;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
};

Rows read_rows(const fs::path& p, std::size_t fields) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error(p.string() + ": cannot be read (is this a batch folder?)");
  Rows r{p, {}, {}};
  std::string line;
  int n = 0;
  std::getline(f, line);
  ++n;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty()) continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(c);
    if (line.back() == ',') cols.emplace_back();
    if (cols.size() != fields)
      throw std::runtime_error(p.string() + ":" + std::to_string(n) + ": " + std::to_string(cols.size()) + " fields; expected " + std::to_string(fields));
    r.rows.push_back(std::move(cols));
    r.lines.push_back(n);
  }
  return r;
}

double num(const Rows& r, std::size_t row, std::size_t col) {
  const std::string& s = r.rows[row][col];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end) throw std::runtime_error(r.file.string() + ":" + std::to_string(r.lines[row]) + ": '" + s + "' is not a number");
  return v;
}

}  // namespace

void write_raw_records(const fs::path& dir, const std::vector<IndexedRun>& runs) {
  fs::create_directories(dir);
  auto runs_csv = open_out(dir / "runs.csv", "run,seed,motion_offset_s,ticks,sim_time_s,sample_interval_s,agents");
  auto arr = open_out(dir / "arrivals.csv", "run,agent,group,t_start,t_arrival,mii_count,time_lost_s");
  auto mii = open_out(dir / "miis.csv", "run,agent,t,deck,x,y");
  auto loss = open_out(dir / "loss.csv", "run,deck,ix,iy,seconds");
  auto dens = open_out(dir / "density.csv", "run,area,area_m2,sample,density");
  auto hz = open_out(dir / "hazards.csv", "run,t,zone,state,speed_factor,avoided,inside,rerouted,cut_off");
  auto hz_events = open_out(dir / "hazard_events.csv", "run,agent,t,deck,x,y,event");
  auto hz_loss = open_out(dir / "hazard_loss.csv", "run,deck,ix,iy,seconds");
  for (const auto& [run, r] : runs) {
    runs_csv << run << ',' << r.seed << ',' << g17(r.motion_offset) << ',' << r.ticks << ',' << g17(r.sim_time) << ','
             << g17(r.sample_interval) << ',' << r.arrivals.size() << '\n';
    for (const auto& a : r.arrivals)
      arr << run << ',' << a.agent << ',' << a.group << ',' << g17(a.t_start) << ',' << (a.t_arrival ? g17(*a.t_arrival) : "")
          << ',' << a.mii_count << ',' << g17(a.time_lost) << '\n';
    for (const auto& m : r.miis)
      mii << run << ',' << m.agent << ',' << g17(m.t) << ',' << m.deck << ',' << g17(m.at.x()) << ',' << g17(m.at.y()) << '\n';
    for (const auto& [cell, s] : r.loss)
      loss << run << ',' << std::get<0>(cell) << ',' << std::get<1>(cell) << ',' << std::get<2>(cell) << ',' << g17(s) << '\n';
    for (const auto& d : r.densities)
      for (std::size_t k = 0; k < d.density.size(); ++k)
        dens << run << ',' << d.area << ',' << g17(d.area_m2) << ',' << k << ',' << g17(d.density[k]) << '\n';
    for (const auto& h : r.hazard_rows)
      hz << run << ',' << g17(h.t) << ',' << h.zone << ',' << hazard::to_string(h.state) << ',' << g17(h.speed_factor) << ',' << (h.avoided ? 1 : 0) << ',' << h.inside
         << ',' << h.rerouted << ',' << h.cut_off << '\n';
    for (const auto& e : r.hazard_events)
      hz_events << run << ',' << e.agent << ',' << g17(e.t) << ',' << e.deck << ',' << g17(e.at.x()) << ',' << g17(e.at.y()) << ','
                << (e.cut_off ? "cut_off" : "rerouted") << '\n';
    for (const auto& [cell, s] : r.hazard_loss)
      hz_loss << run << ',' << std::get<0>(cell) << ',' << std::get<1>(cell) << ',' << std::get<2>(cell) << ',' << g17(s) << '\n';
  }
  for (auto* f : {&runs_csv, &arr, &mii, &loss, &dens, &hz, &hz_events, &hz_loss})
    if (!*f) throw std::runtime_error("cannot write the raw records in " + dir.string());
}

std::vector<IndexedRun> read_raw_records(const fs::path& dir) {
  const Rows runs = read_rows(dir / "runs.csv", 7);
  std::map<std::uint32_t, analysis::RunRecord> by_run;
  for (std::size_t i = 0; i < runs.rows.size(); ++i) {
    analysis::RunRecord r;
    const auto run = static_cast<std::uint32_t>(num(runs, i, 0));
    r.seed = std::stoull(runs.rows[i][1]);
    r.motion_offset = num(runs, i, 2);
    r.ticks = std::stoull(runs.rows[i][3]);
    r.sim_time = num(runs, i, 4);
    r.sample_interval = num(runs, i, 5);
    if (!by_run.emplace(run, std::move(r)).second)
      throw std::runtime_error((dir / "runs.csv").string() + ":" + std::to_string(runs.lines[i]) + ": run " + std::to_string(run) + " twice");
  }
  auto record = [&](const Rows& rows, std::size_t i) -> analysis::RunRecord& {
    const auto run = static_cast<std::uint32_t>(num(rows, i, 0));
    auto it = by_run.find(run);
    if (it == by_run.end()) throw std::runtime_error(rows.file.string() + ":" + std::to_string(rows.lines[i]) + ": run " + std::to_string(run) + " is not in runs.csv");
    return it->second;
  };
  const Rows arr = read_rows(dir / "arrivals.csv", 7);
  for (std::size_t i = 0; i < arr.rows.size(); ++i) {
    analysis::Arrival a;
    a.agent = static_cast<std::uint32_t>(num(arr, i, 1));
    a.group = arr.rows[i][2];
    a.t_start = num(arr, i, 3);
    if (!arr.rows[i][4].empty()) a.t_arrival = num(arr, i, 4);
    a.mii_count = static_cast<std::uint32_t>(num(arr, i, 5));
    a.time_lost = num(arr, i, 6);
    record(arr, i).arrivals.push_back(std::move(a));
  }
  const Rows mii = read_rows(dir / "miis.csv", 6);
  for (std::size_t i = 0; i < mii.rows.size(); ++i)
    record(mii, i).miis.push_back({static_cast<std::uint32_t>(num(mii, i, 1)), num(mii, i, 2),
                                   static_cast<std::uint16_t>(num(mii, i, 3)), Vec2(num(mii, i, 4), num(mii, i, 5))});
  const Rows loss = read_rows(dir / "loss.csv", 5);
  for (std::size_t i = 0; i < loss.rows.size(); ++i)
    record(loss, i).loss[{static_cast<std::uint16_t>(num(loss, i, 1)), static_cast<int>(num(loss, i, 2)), static_cast<int>(num(loss, i, 3))}] =
        num(loss, i, 4);
  const Rows dens = read_rows(dir / "density.csv", 5);
  for (std::size_t i = 0; i < dens.rows.size(); ++i) {
    auto& r = record(dens, i);
    const std::string& area = dens.rows[i][1];
    if (r.densities.empty() || r.densities.back().area != area) {
      bool found = false;
      for (auto& d : r.densities) found = found || d.area == area;
      if (!found) r.densities.push_back({area, num(dens, i, 2), {}});
    }
    for (auto& d : r.densities)
      if (d.area == area) d.density.push_back(num(dens, i, 4));
  }
  // Hazards: files a batch made before them does not have.
  auto optional_rows = [&](const char* name, std::size_t fields) { return fs::exists(dir / name) ? read_rows(dir / name, fields) : Rows{}; };
  auto count = [](const Rows& rows, std::size_t i, std::size_t col) {
    const std::string& s = rows.rows[i][col];
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error(rows.file.string() + ":" + std::to_string(rows.lines[i]) + ": '" + s + "' is not a count");
    return static_cast<std::size_t>(std::stoull(s));
  };
  const Rows hz = optional_rows("hazards.csv", 9);
  for (std::size_t i = 0; i < hz.rows.size(); ++i) {
    scene::HazardRecord h;
    h.t = num(hz, i, 1);
    h.zone = hz.rows[i][2];
    const auto state = hazard::zone_state_named(hz.rows[i][3]);
    if (!state) throw std::runtime_error(hz.file.string() + ":" + std::to_string(hz.lines[i]) + ": '" + hz.rows[i][3] + "' is not a zone state");
    h.state = *state;
    h.speed_factor = num(hz, i, 4);
    const std::size_t avoided = count(hz, i, 5);
    if (avoided > 1) throw std::runtime_error(hz.file.string() + ":" + std::to_string(hz.lines[i]) + ": avoided is " + std::to_string(avoided) + ", not 0 or 1");
    h.avoided = avoided == 1;
    h.inside = count(hz, i, 6);
    h.rerouted = count(hz, i, 7);
    h.cut_off = count(hz, i, 8);
    record(hz, i).hazard_rows.push_back(std::move(h));
  }
  const Rows hz_events = optional_rows("hazard_events.csv", 7);
  for (std::size_t i = 0; i < hz_events.rows.size(); ++i) {
    const std::string& kind = hz_events.rows[i][6];
    if (kind != "rerouted" && kind != "cut_off")
      throw std::runtime_error(hz_events.file.string() + ":" + std::to_string(hz_events.lines[i]) + ": '" + kind + "' is not rerouted or cut_off");
    const std::size_t agent = count(hz_events, i, 1), deck = count(hz_events, i, 3);
    if (agent > 0xffffffffu || deck > 0xffffu)
      throw std::runtime_error(hz_events.file.string() + ":" + std::to_string(hz_events.lines[i]) + ": agent or deck out of range");
    record(hz_events, i).hazard_events.push_back({static_cast<std::uint32_t>(agent), num(hz_events, i, 2),
                                                  static_cast<std::uint16_t>(deck),
                                                  Vec2(num(hz_events, i, 4), num(hz_events, i, 5)), kind == "cut_off"});
  }
  const Rows hz_loss = optional_rows("hazard_loss.csv", 5);
  for (std::size_t i = 0; i < hz_loss.rows.size(); ++i)
    record(hz_loss, i).hazard_loss[{static_cast<std::uint16_t>(num(hz_loss, i, 1)), static_cast<int>(num(hz_loss, i, 2)),
                                    static_cast<int>(num(hz_loss, i, 3))}] = num(hz_loss, i, 4);
  std::vector<IndexedRun> out;
  for (auto& [run, r] : by_run) out.emplace_back(run, std::move(r));
  return out;
}

}  // namespace velos::server
