#pragma once
/// FDS device output (CHID_devc.csv) turned into a hazard time table (docs/hazards.md, "From
/// FDS"). FDS writes two header rows, units then device IDs (the first column "s" / "Time"), then
/// one row per output time; it does not write the quantity, so a map names it for each device
/// used: `device,zone,quantity` with quantity visibility (m), extinction (1/m) or temperature (C).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/hazard/HazardTimeline.hpp"

namespace velos::hazard {

enum class FdsQuantity { Visibility, Extinction, Temperature };

struct FdsDeviceMap {
  std::string device, zone;
  FdsQuantity quantity{FdsQuantity::Visibility};
  int line{0};
};

/// The columns of a _devc.csv file: times and, by device ID, values.
struct FdsDevices {
  std::string file;
  std::vector<double> time;  ///< s
  std::vector<std::string> ids, units;
  std::vector<std::vector<double>> values;  ///< values[device][row]
  [[nodiscard]] int index(const std::string& id) const;
};

struct FdsConversion {
  double visibility_constant{3.0};  ///< C of S = C / K (FDS's default VISIBILITY_FACTOR)
  double clear_visibility_m{30.0};  ///< at or above this the zone is passable (FDS caps visibility at 30 m)
  std::optional<double> impassable_temperature_c;  ///< required when a temperature device is mapped
  double visibility_step{0.05};  ///< a new row when a zone's visibility changes by more than this fraction
};

/// Reads a _devc.csv file. Throws scene::InputError (file, line, column) on a malformed one.
FdsDevices read_fds_devices(const std::filesystem::path& file);
/// Reads the map `device,zone,quantity`. Throws scene::InputError.
std::vector<FdsDeviceMap> read_fds_map(const std::filesystem::path& file);
/// The time table: for each zone of the map, at each FDS output time, the worst of its devices
/// (lowest visibility, highest temperature); a row whenever the zone's state changes or its
/// visibility moves by more than `visibility_step`. Throws scene::InputError for a device the
/// file does not have, units that do not fit the quantity, or a temperature without a threshold.
std::vector<ZoneChange> convert_fds(const FdsDevices& devices, const std::vector<FdsDeviceMap>& map,
                                    const std::string& map_file, const FdsConversion& options);
/// Writes `rows` as a time table CSV (the header t,area,state,speed_factor,visibility_m,water_depth_m).
void write_timeline(std::ostream& out, const std::vector<ZoneChange>& rows);

}  // namespace velos::hazard
