#include "render/timeline/SourceFiles.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "common/scene/SceneLoader.hpp"
#include "idl/transport/AgentCodes.hpp"
#include "render/timeline/SessionEvents.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "server/session/RecordedRun.hpp"

namespace velos::render {

namespace fs = std::filesystem;

namespace {

// Bounds of what a file VELOS wrote can hold; beyond, the file is damaged or not ours.
constexpr sqlite3_int64 kMaxAgentId = 10'000'000;
constexpr double kMaxTime = 1e7;  // s, 115 days

class Db {
 public:
  explicit Db(const fs::path& file) : file_(file.string()) {
    if (!fs::is_regular_file(file)) throw std::runtime_error(file_ + ": no such file");
    if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      sqlite3_close(db_);
      db_ = nullptr;
      throw std::runtime_error(file_ + ": cannot be opened as SQLite");
    }
  }
  ~Db() {
    // A statement left by an exception mid-read would keep the connection open (and leak it).
    while (sqlite3_stmt* s = sqlite3_next_stmt(db_, nullptr)) sqlite3_finalize(s);
    sqlite3_close(db_);
  }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  bool has_table(const char* name) {
    sqlite3_stmt* s = prepare("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?;");
    sqlite3_bind_text(s, 1, name, -1, SQLITE_STATIC);
    const bool yes = sqlite3_step(s) == SQLITE_ROW && sqlite3_column_int(s, 0) > 0;
    sqlite3_finalize(s);
    return yes;
  }
  sqlite3_stmt* prepare(const char* sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(file_ + ": not a file VELOS wrote (" + sqlite3_errmsg(db_) + ")");
    return s;
  }
  std::map<std::string, std::string> meta() {
    std::map<std::string, std::string> m;
    sqlite3_stmt* s = prepare("SELECT key, value FROM meta;");
    while (sqlite3_step(s) == SQLITE_ROW) {
      if (!sqlite3_column_text(s, 0)) continue;
      m[reinterpret_cast<const char*>(sqlite3_column_text(s, 0))] =
          sqlite3_column_text(s, 1) ? reinterpret_cast<const char*>(sqlite3_column_text(s, 1)) : "";
    }
    sqlite3_finalize(s);
    return m;
  }
  const std::string& file() const { return file_; }

 private:
  sqlite3* db_{nullptr};
  std::string file_;
};

std::uint8_t status_code(const unsigned char* text) {
  const std::string s = text ? reinterpret_cast<const char*>(text) : "";
  if (s == "waiting") return sample_status::kWaiting;
  if (s == "responding") return sample_status::kResponding;
  if (s == "interrupted") return sample_status::kInterrupted;
  if (s == "arrived") return sample_status::kArrived;
  if (s == "removed") return sample_status::kRemoved;
  return sample_status::kMoving;
}

LoadedSource load_run(const fs::path& file, const std::optional<fs::path>& scene_override) {
  Db db(file);
  auto meta = db.meta();
  std::vector<std::string> overrides;
  if (auto it = meta.find("overrides"); it != meta.end() && !it->second.empty()) {
    const auto j = nlohmann::json::parse(it->second, nullptr, false);
    if (!j.is_array()) throw std::runtime_error(db.file() + ": meta 'overrides' is not a JSON array");
    for (const auto& o : j) {
      if (!o.is_string()) throw std::runtime_error(db.file() + ": meta 'overrides' holds a " + std::string(o.type_name()) + ", not KEY=VALUE text");
      overrides.push_back(o.get<std::string>());
    }
  }
  fs::path scene_file;
  if (scene_override) scene_file = scene::scene_file(*scene_override);
  else if (auto it = meta.find("scene_file"); it != meta.end()) scene_file = it->second;
  else throw std::runtime_error(db.file() + ": the run does not name its scene file (written before VELOS recorded it): give --scene");
  LoadedSource out;
  out.kind = LoadedSource::Kind::Run;
  out.scene = scene::load_scene(scene_file, meta.count("case") ? meta["case"] : "", overrides);
  out.timeline = std::make_unique<Timeline>(out.scene);
  Timeline& tl = *out.timeline;

  std::vector<std::string> groups;
  {
    sqlite3_stmt* s = db.prepare("SELECT id, grp FROM agents ORDER BY id;");
    while (sqlite3_step(s) == SQLITE_ROW) {
      const sqlite3_int64 raw = sqlite3_column_int64(s, 0);
      if (raw < 0 || raw > kMaxAgentId) throw std::runtime_error(db.file() + ": agent id " + std::to_string(raw) + " out of range");
      const auto id = static_cast<std::size_t>(raw);
      if (groups.size() <= id) groups.resize(id + 1);
      if (const auto* g = sqlite3_column_text(s, 1)) groups[id] = reinterpret_cast<const char*>(g);
    }
    sqlite3_finalize(s);
  }
  tl.set_groups(group_indices(out.scene, groups));

  std::map<std::int64_t, ShipSample> ships;
  if (db.has_table("ship")) {
    sqlite3_stmt* s = db.prepare("SELECT tick, surge, sway, heave, roll, pitch, yaw FROM ship;");
    while (sqlite3_step(s) == SQLITE_ROW) {
      ShipSample sh;
      for (int k = 0; k < 3; ++k) {
        sh.translation[k] = sqlite3_column_double(s, 1 + k);
        sh.rotation[k] = sqlite3_column_double(s, 4 + k);
      }
      if (out.scene.motion.source == scene::MotionSourceKind::Rao) {
        sh.hs = out.scene.motion.spectrum.hs;
        sh.tp = out.scene.motion.spectrum.tp;
        sh.heading = out.scene.motion.heading_deg * M_PI / 180.0;
      }
      ships[sqlite3_column_int64(s, 0)] = sh;
    }
    sqlite3_finalize(s);
  } else if (out.scene.motion.source != scene::MotionSourceKind::None) {
    std::fprintf(stderr, "warning: %s has no ship table (an older run): the ship is drawn upright\n", db.file().c_str());
  }

  sqlite3_stmt* s = db.prepare("SELECT tick, t, agent, deck, x, y, vx, vy, status FROM samples ORDER BY tick, agent;");
  Sample cur;
  std::int64_t tick = -1;
  auto flush = [&] {
    if (tick < 0) return;
    if (auto it = ships.find(tick); it != ships.end()) cur.ship = it->second;
    tl.add(std::move(cur));
    cur = Sample{};
  };
  while (sqlite3_step(s) == SQLITE_ROW) {
    const std::int64_t k = sqlite3_column_int64(s, 0);
    if (k != tick) {
      flush();
      tick = k;
      cur.t = sqlite3_column_double(s, 1);
      if (!std::isfinite(cur.t) || std::abs(cur.t) > kMaxTime)
        throw std::runtime_error(db.file() + ": sample time " + std::to_string(cur.t) + " at tick " + std::to_string(k) + " is not a time");
    }
    const sqlite3_int64 id = sqlite3_column_int64(s, 2);
    if (id < 0 || id > kMaxAgentId) throw std::runtime_error(db.file() + ": agent id " + std::to_string(id) + " out of range");
    AgentSample a;
    a.id = static_cast<std::uint32_t>(id);
    a.deck = static_cast<std::uint16_t>(sqlite3_column_int(s, 3));
    a.x = static_cast<float>(sqlite3_column_double(s, 4));
    a.y = static_cast<float>(sqlite3_column_double(s, 5));
    a.vx = static_cast<float>(sqlite3_column_double(s, 6));
    a.vy = static_cast<float>(sqlite3_column_double(s, 7));
    a.status = status_code(sqlite3_column_text(s, 8));
    cur.agents.push_back(a);
  }
  flush();
  sqlite3_finalize(s);
  if (tl.empty()) throw std::runtime_error(db.file() + ": the run has no samples");

  s = db.prepare("SELECT t, kind FROM events WHERE kind = 'mii_started' ORDER BY tick;");
  while (sqlite3_step(s) == SQLITE_ROW) tl.mii(sqlite3_column_double(s, 0));
  sqlite3_finalize(s);
  // The scene's hazard zones close and open as its time table says (docs/hazards.md): drawn as doors.
  for (const auto& c : out.scene.hazards.changes) tl.door(c.t, c.zone, c.state != hazard::ZoneState::Impassable);
  return out;
}

LoadedSource load_recording(const fs::path& file, const std::optional<fs::path>& scene_override) {
  const server::SessionReader rec(file);
  LoadedSource out;
  out.kind = LoadedSource::Kind::Recording;
  std::vector<std::string> groups;
  if (scene_override) {
    out.scene = scene::load_scene(scene::scene_file(*scene_override), rec.meta("case"));
    try {  // the populations (colours) still come from the recorded scene if it is here
      groups = server::host_of_recording(rec)->group_names();
    } catch (const std::exception&) {
      std::fprintf(stderr, "warning: the recorded scene %s is not here: one colour for every population\n", rec.meta("scene_file").c_str());
    }
  } else {
    const auto host = server::host_of_recording(rec);
    out.scene = host->scene();
    groups = host->group_names();
  }
  out.timeline = std::make_unique<Timeline>(out.scene);
  Timeline& tl = *out.timeline;
  tl.set_groups(group_indices(out.scene, groups));
  const double dt = std::strtod(rec.meta("dt").c_str(), nullptr);
  if (!(dt > 0 && dt < 10)) throw std::runtime_error(file.string() + ": meta dt '" + rec.meta("dt") + "' is not a time step in s");

  // Each reset starts a run at tick 0 again: on the timeline the runs follow each other, the next
  // starting one tick after the reset's time in the last (a run may have no frame at all).
  const std::vector<Event> events = rec.events();
  std::vector<double> offset{0.0};
  for (const Event& e : events)
    if (e.kind() == EventKind::EVENT_RESET) offset.push_back(offset.back() + e.sim_time() + dt);
  const auto ticks = rec.frame_ticks();
  for (const auto& [run, tick] : ticks)
    if (run >= offset.size()) throw std::runtime_error(file.string() + ": frames of run " + std::to_string(run) + " but only " +
                                                       std::to_string(offset.size() - 1) + " resets in the events");
  auto t_of = [&](std::uint32_t run, double t) { return offset[std::min<std::size_t>(run, offset.size() - 1)] + t; };

  std::map<std::pair<std::uint32_t, std::uint64_t>, ShipSample> ships;
  for (const auto& r : rec.ships()) {
    ShipSample sh;
    sh.translation = Vec3(r.translation[0], r.translation[1], r.translation[2]);
    sh.rotation = Vec3(r.rotation[0], r.rotation[1], r.rotation[2]);
    sh.hs = r.hs;
    sh.tp = r.tp;
    sh.heading = r.heading;
    ships[{r.run, r.tick}] = sh;
  }
  for (const auto& [run, tick] : ticks) {
    Sample s;
    s.t = t_of(run, static_cast<double>(tick) * dt);
    for (const AgentState& a : rec.frame(run, tick))
      s.agents.push_back({a.id(), a.deck(), a.x(), a.y(), a.vx(), a.vy(), a.status(),
                          (a.flags() & transport::agent_flag::kAvatar) != 0});
    if (auto it = ships.find({run, tick}); it != ships.end()) s.ship = it->second;
    tl.add(std::move(s));
  }
  if (tl.empty()) throw std::runtime_error(file.string() + ": the recording has no frames");
  if (ships.empty() && out.scene.motion.source != scene::MotionSourceKind::None)
    std::fprintf(stderr, "warning: %s has no ship table (an older recording): the ship is drawn upright\n", file.c_str());

  std::uint32_t run = 0;
  for (const Event& e : events) {
    if (e.kind() == EventKind::EVENT_RESET) {
      ++run;
      tl.reset(t_of(run, 0.0));
      continue;
    }
    apply_event(tl, e, t_of(run, e.sim_time()));
  }
  return out;
}

}  // namespace

std::vector<std::uint16_t> group_indices(const scene::Scene& scene, const std::vector<std::string>& names) {
  std::map<std::string, std::uint16_t> index;
  for (const auto& p : scene.populations) index.emplace(p.name, static_cast<std::uint16_t>(index.size()));
  std::vector<std::uint16_t> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(index.emplace(n, static_cast<std::uint16_t>(index.size())).first->second);
  return out;
}

std::optional<LoadedSource::Kind> source_kind(const fs::path& file) {
  try {
    Db db(file);
    if (db.has_table("frames") && db.has_table("inputs")) return LoadedSource::Kind::Recording;
    if (db.has_table("samples") && db.has_table("agents")) return LoadedSource::Kind::Run;
  } catch (const std::runtime_error&) {
  }
  return std::nullopt;
}

LoadedSource load_source(const fs::path& file, const std::optional<fs::path>& scene_override) {
  const auto kind = source_kind(file);
  if (!kind) {
    if (!fs::is_regular_file(file)) throw std::runtime_error(file.string() + ": no such file");
    throw std::runtime_error(file.string() + ": not a run's trajectories.sqlite (velos-sim run) nor a session recording (velos-server --record)");
  }
  return *kind == LoadedSource::Kind::Run ? load_run(file, scene_override) : load_recording(file, scene_override);
}

}  // namespace velos::render
