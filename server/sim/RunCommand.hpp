#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace velos::server {

struct RunOptions {
  std::filesystem::path scene;
  std::string case_name;
  std::uint64_t seed{1};
  bool seed_given{false};
  std::vector<std::string> overrides;
  std::filesystem::path out;
  unsigned threads{1};  ///< for the crowd's step; the run's results do not depend on it
};

/// One run: DIR/arrivals.csv, DIR/trajectories.sqlite, DIR/summary.json. Returns the exit status.
int run_once(const RunOptions& o);

}  // namespace velos::server
