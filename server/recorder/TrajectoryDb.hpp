#pragma once
/// A run's trajectories in one SQLite file: the agents, samples of their state at a fixed
/// interval, and the events. Tables (docs/outputs.md): meta(key, value); agents(id, grp, role,
/// demographic, max_speed_m_s); samples(tick, t, agent, deck, x, y, vx, vy, status);
/// events(tick, t, agent, kind); ship(tick, t, surge, sway, heave, roll, pitch, yaw) at each sample.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/crowd/Simulation.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace velos::server {

class TrajectoryDb {
 public:
  /// Creates (replacing) `file`. `meta` rows are written as given.
  TrajectoryDb(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& meta);
  ~TrajectoryDb();
  TrajectoryDb(const TrajectoryDb&) = delete;
  TrajectoryDb& operator=(const TrajectoryDb&) = delete;

  void write_agents(const crowd::Crowd& crowd, const std::vector<std::string>& group_names);
  /// Every agent's state now.
  void write_sample(const crowd::Simulation& sim);
  /// The events of the last tick.
  void write_events(const crowd::Simulation& sim);
  /// Commits; the file is complete after this (the destructor calls it too).
  void close();

 private:
  void exec(const char* sql);
  sqlite3* db_{nullptr};
  sqlite3_stmt* sample_{nullptr};
  sqlite3_stmt* event_{nullptr};
  sqlite3_stmt* ship_{nullptr};
  std::string file_;
};

}  // namespace velos::server
