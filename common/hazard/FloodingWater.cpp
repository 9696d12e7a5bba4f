#include "common/hazard/FloodingWater.hpp"

#include <algorithm>
#include <fstream>

#include "common/hazard/WadingSpeed.hpp"
#include "common/io/CsvFields.hpp"
#include "common/io/CsvReader.hpp"
#include "common/scene/SceneError.hpp"

namespace velos::hazard {

namespace {

// The 1-based column of field k of a line split on commas.
int column_of(const std::string& line, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < k; ++i) at = line.find(',', at) + 1;
  return static_cast<int>(at) + 1;
}

}  // namespace

std::vector<ZoneChange> flooding_water_rows(const std::filesystem::path& flooding, const std::vector<std::string>& zones) {
  // The header, as CsvReader finds it: the first line that is neither blank nor a comment.
  std::ifstream f(flooding);
  std::string header;
  int header_line = 0;
  while (std::getline(f, header)) {
    ++header_line;
    const std::string t = io::trim_field(header);
    if (!t.empty() && t[0] != '#') break;
  }
  const std::vector<std::string> names = io::split_fields(header);
  std::vector<std::string> columns, zone_of;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k].rfind(kWaterDepthColumn, 0) != 0) continue;
    const std::string zone = names[k].substr(std::string(kWaterDepthColumn).size());
    if (std::find(zones.begin(), zones.end(), zone) == zones.end())
      throw scene::InputError(flooding.string(), header_line, column_of(header, k), "no hazard zone '" + zone + "' for column " + names[k],
                              zones.empty() ? "hazards.zones in the scene" : "water_depth_m:ZONE for a zone of hazards.zones");
    if (std::find(columns.begin(), columns.end(), names[k]) != columns.end())
      throw scene::InputError(flooding.string(), header_line, column_of(header, k), "column " + names[k] + " twice",
                              "one water_depth_m:ZONE column per zone");
    columns.push_back(names[k]);
    zone_of.push_back(zone);
  }
  if (columns.empty()) return {};
  const io::CsvColumns c = io::read_csv_columns(flooding, [&] {
    std::vector<std::string> required{"t"};
    required.insert(required.end(), columns.begin(), columns.end());
    return required;
  }(), {}, "t,heel_deg,trim_deg,water_depth_m:ZONE,...");
  std::vector<ZoneChange> rows;
  const WadingSpeedLaw wading;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const auto& depth = c.column(columns[k]);
    double last = 0.0;
    for (std::size_t i = 0; i < c.rows(); ++i) {
      const double d = depth[i];
      if (d < 0.0)
        throw scene::InputError(c.file, c.lines[i], 0, "a negative water depth in " + columns[k], "m of standing water, >= 0");
      if (d == last) continue;
      ZoneChange z;
      z.t = c.column("t")[i];
      z.zone = zone_of[k];
      z.state = d == 0.0 ? ZoneState::Passable : d <= wading.deepest ? ZoneState::Slowed : ZoneState::Impassable;
      z.water_depth_m = d;
      z.line = c.lines[i];
      rows.push_back(std::move(z));
      last = d;
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ZoneChange& a, const ZoneChange& b) { return a.t < b.t; });
  return rows;
}

}  // namespace velos::hazard
