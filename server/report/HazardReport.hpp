#pragma once
/// The hazards' part of a batch report (docs/hazards.md): the zones drawn on the deck maps, a map
/// per case of where people were rerouted, cut off and slowed, and a section of tables: when each
/// zone became unavailable, who was rerouted and cut off, what the hazards cost against the
/// baseline case.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace velos::server {

/// A zone as a case's hazard_zones.csv gives it (CaseOutputs.cpp).
struct ReportedZone {
  std::string name;
  unsigned deck{0};
  double x_min{0}, y_min{0}, x_max{0}, y_max{0};
  std::string worst_state;  ///< passable, slowed, avoided or impassable
  std::string unavailable_from;  ///< s, or empty
  std::vector<std::pair<double, double>> outline;  ///< a polygon zone's vertices (m); empty: the box
};
/// The zones of `case_dir`, none if it has no hazard_zones.csv.
std::vector<ReportedZone> read_reported_zones(const std::filesystem::path& case_dir);

/// The colour (#rrggbb) a zone is drawn in for its worst state.
const char* zone_colour(const std::string& worst_state);

/// gnuplot commands drawing `zones` as outlined boxes with their names, under the data.
std::string gnuplot_zone_objects(const std::vector<ReportedZone>& zones);

/// For each case of `dir` with a zone that was not always passable, `out/hazard_map_CASE.{png,svg}`:
/// the zones, the seconds lost to their slowing, where people were rerouted and cut off. Returns
/// the cases drawn.
std::vector<std::string> plot_hazard_maps(const std::filesystem::path& dir, const std::filesystem::path& out,
                                          const std::vector<std::string>& cases);

/// The report's "Hazards" section from the batch's summary.json, or empty if no case has hazards.
std::string hazard_section(const nlohmann::json& summary, const std::vector<std::string>& cases);

}  // namespace velos::server
