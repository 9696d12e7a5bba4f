#pragma once
/// The time table of the hazard zones' states: a CSV `t,area,state,speed_factor,visibility_m,
/// water_depth_m` written by hand or by a converter (docs/hazards.md). Each row sets a zone's state
/// from time t on, until the zone's next row.
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace velos::hazard {

enum class ZoneState { Passable, Slowed, Impassable };

[[nodiscard]] const char* to_string(ZoneState s);
/// The state `name` names ("passable", "slowed", "impassable"), or nothing.
[[nodiscard]] std::optional<ZoneState> zone_state_named(std::string_view name);

struct ZoneChange {
  double t{0.0};  ///< s after the start of the run
  std::string zone;
  ZoneState state{ZoneState::Passable};
  double speed_factor{1.0};  ///< of the walkers' speed inside the zone, before smoke
  double visibility_m{std::numeric_limits<double>::infinity()};  ///< m; infinite: clear air
  double water_depth_m{0.0};  ///< m of standing water (WadingSpeedLaw); 0: dry
  int line{0};  ///< 1-based, in the file it came from
};

/// Reads a time table. Every zone it names must be in `zones`; rows may come in any order and are
/// returned sorted by time (rows of the same time in file order). Throws scene::InputError
/// (file, line, column, what was expected) on anything else: an unknown zone or state, a value out
/// of range, a missing column, a water depth deeper than the wading law's data for a zone that is
/// not impassable.
std::vector<ZoneChange> load_timeline(const std::filesystem::path& file, const std::vector<std::string>& zones);

}  // namespace velos::hazard
