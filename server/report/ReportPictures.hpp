#pragma once
/// The pictures of a report, rendered through the renderer (render/): for one run of a case, the
/// deck at its moment of peak density, the case's maps of lost time and MIIs drawn on the deck's
/// plan, and a video of the run.
#include <filesystem>
#include <optional>
#include <string>

namespace velos::server {

struct CasePictures {
  std::string still;      ///< file name in the report folder
  std::string heat_map;   ///< empty when the case lost no time
  std::string video;      ///< empty without video
  double peak_t{0.0};     ///< s
  double peak_density{0.0};  ///< persons/m^2
  std::string peak_area;  ///< the measurement area it was in (or "a 2 m x 2 m cell")
};

/// Draws the pictures of case `name` from `run` (a run's trajectories.sqlite or a session
/// recording) into `out`, with the case's loss_map.csv and mii_map.csv from `case_dir`.
CasePictures draw_case_pictures(const std::filesystem::path& run, const std::filesystem::path& case_dir, const std::filesystem::path& out,
                                const std::string& name, bool video);

}  // namespace velos::server
