#include "server/recorder/TrajectoryDb.hpp"

#include <sqlite3.h>

#include <stdexcept>

namespace velos::server {

namespace {
const char* event_name(crowd::EventKind k) {
  switch (k) {
    case crowd::EventKind::Started: return "started";
    case crowd::EventKind::Arrived: return "arrived";
    case crowd::EventKind::MiiStarted: return "mii_started";
    case crowd::EventKind::MiiEnded: return "mii_ended";
    case crowd::EventKind::NoRoute: return "no_route";
    case crowd::EventKind::Rerouted: return "rerouted";
    case crowd::EventKind::CutOff: return "cut_off";
  }
  return "unknown";
}
}  // namespace

TrajectoryDb::TrajectoryDb(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& meta)
    : file_(file.string()) {
  std::filesystem::remove(file);
  if (sqlite3_open(file_.c_str(), &db_) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot create " + file_ + ": " + msg);
  }
  exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF;");
  exec("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
       "CREATE TABLE agents(id INTEGER PRIMARY KEY, grp TEXT, role TEXT, demographic INTEGER, max_speed_m_s REAL);"
       "CREATE TABLE samples(tick INTEGER, t REAL, agent INTEGER, deck INTEGER, x REAL, y REAL, vx REAL, vy REAL, status TEXT);"
       "CREATE TABLE events(tick INTEGER, t REAL, agent INTEGER, kind TEXT);"
       "CREATE TABLE ship(tick INTEGER PRIMARY KEY, t REAL, surge REAL, sway REAL, heave REAL, roll REAL, pitch REAL, yaw REAL);");
  exec("BEGIN;");
  sqlite3_stmt* m = nullptr;
  sqlite3_prepare_v2(db_, "INSERT INTO meta VALUES(?, ?);", -1, &m, nullptr);
  for (const auto& [k, v] : meta) {
    sqlite3_bind_text(m, 1, k.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(m, 2, v.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_step(m);
    sqlite3_reset(m);
  }
  sqlite3_finalize(m);
  sqlite3_prepare_v2(db_, "INSERT INTO samples VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?);", -1, &sample_, nullptr);
  sqlite3_prepare_v2(db_, "INSERT INTO events VALUES(?, ?, ?, ?);", -1, &event_, nullptr);
  sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO ship VALUES(?, ?, ?, ?, ?, ?, ?, ?);", -1, &ship_, nullptr);
}

TrajectoryDb::~TrajectoryDb() {
  try {
    close();
  } catch (...) {
  }
}

void TrajectoryDb::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error("SQLite " + file_ + ": " + msg);
  }
}

void TrajectoryDb::write_agents(const crowd::Crowd& c, const std::vector<std::string>& group_names) {
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_, "INSERT INTO agents VALUES(?, ?, ?, ?, ?);", -1, &s, nullptr);
  for (std::size_t i = 0; i < c.size(); ++i) {
    sqlite3_bind_int64(s, 1, c.id[i]);
    sqlite3_bind_text(s, 2, group_names.at(c.id[i]).c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(s, 3, c.role[i] == crowd::AgentRole::Crew ? "crew" : "passenger", -1, SQLITE_STATIC);
    sqlite3_bind_int(s, 4, c.demographic[i]);
    sqlite3_bind_double(s, 5, c.max_speed[i]);
    sqlite3_step(s);
    sqlite3_reset(s);
  }
  sqlite3_finalize(s);
}

void TrajectoryDb::write_sample(const crowd::Simulation& sim) {
  const ship::ShipState& ship = sim.ship();
  sqlite3_bind_int64(ship_, 1, static_cast<sqlite3_int64>(sim.tick()));
  sqlite3_bind_double(ship_, 2, sim.time());
  for (int k = 0; k < 3; ++k) {
    sqlite3_bind_double(ship_, 3 + k, ship.translation[k]);
    sqlite3_bind_double(ship_, 6 + k, ship.rotation[k]);
  }
  if (sqlite3_step(ship_) != SQLITE_DONE) throw std::runtime_error("SQLite " + file_ + ": " + sqlite3_errmsg(db_));
  sqlite3_reset(ship_);
  const crowd::Crowd& c = sim.crowd();
  for (std::size_t i = 0; i < c.size(); ++i) {
    sqlite3_bind_int64(sample_, 1, static_cast<sqlite3_int64>(sim.tick()));
    sqlite3_bind_double(sample_, 2, sim.time());
    sqlite3_bind_int64(sample_, 3, c.id[i]);
    sqlite3_bind_int(sample_, 4, c.deck[i]);
    sqlite3_bind_double(sample_, 5, c.position[i].x());
    sqlite3_bind_double(sample_, 6, c.position[i].y());
    sqlite3_bind_double(sample_, 7, c.velocity[i].x());
    sqlite3_bind_double(sample_, 8, c.velocity[i].y());
    sqlite3_bind_text(sample_, 9, crowd::to_string(c.status[i]), -1, SQLITE_STATIC);
    if (sqlite3_step(sample_) != SQLITE_DONE) throw std::runtime_error("SQLite " + file_ + ": " + sqlite3_errmsg(db_));
    sqlite3_reset(sample_);
  }
}

void TrajectoryDb::write_events(const crowd::Simulation& sim) {
  for (const auto& e : sim.events()) {
    sqlite3_bind_int64(event_, 1, static_cast<sqlite3_int64>(e.tick));
    sqlite3_bind_double(event_, 2, static_cast<double>(e.tick) * sim.dt());
    sqlite3_bind_int64(event_, 3, e.agent);
    sqlite3_bind_text(event_, 4, event_name(e.kind), -1, SQLITE_STATIC);
    sqlite3_step(event_);
    sqlite3_reset(event_);
  }
}

void TrajectoryDb::close() {
  if (!db_) return;
  sqlite3_finalize(sample_);
  sqlite3_finalize(event_);
  sqlite3_finalize(ship_);
  sample_ = event_ = ship_ = nullptr;
  exec("COMMIT;");
  sqlite3_close(db_);
  db_ = nullptr;
}

}  // namespace velos::server
