#pragma once
/// Which rooms a flooding fills, and when: the flooding file's columns `water_depth_m:ZONE` (m of
/// standing water in hazard zone ZONE at t; docs/hazards.md, "Flooding"), turned into rows of the
/// zones' time table: dry is passable, up to the wading law's 0.9 m slowed by it, deeper impassable.
#include <filesystem>
#include <string>
#include <vector>

#include "common/hazard/HazardTimeline.hpp"

namespace velos::hazard {

/// The prefix of a water-depth column of a flooding file.
inline constexpr const char* kWaterDepthColumn = "water_depth_m:";

/// The time-table rows of `flooding`'s water-depth columns, by time: a row wherever a zone's depth
/// changes (a depth holds from its row to the next; the first row of a dry zone gives none). Every
/// zone they name must be in `zones`. Throws scene::InputError (file, line, column) on an unknown
/// zone, a negative or missing depth.
std::vector<ZoneChange> flooding_water_rows(const std::filesystem::path& flooding, const std::vector<std::string>& zones);

}  // namespace velos::hazard
