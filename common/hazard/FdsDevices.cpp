#include "common/hazard/FdsDevices.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>

#include "common/io/CsvFields.hpp"
#include "common/scene/SceneError.hpp"

namespace velos::hazard {

using scene::InputError;

namespace {

// A field as FDS or a hand writes it: spaces and double quotes around it are not part of it.
std::string clean(std::string_view s) { return io::trim_field(s, /*quotes=*/true); }

bool number(const std::string& s, double& v) {
  std::string_view t = s;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc{} && end == t.data() + t.size() && std::isfinite(v);
}

const char* expected_units(FdsQuantity q) {
  switch (q) {
    case FdsQuantity::Visibility: return "m";
    case FdsQuantity::Extinction: return "1/m";
    case FdsQuantity::Temperature: return "C";
  }
  return "";
}

}  // namespace

int FdsDevices::index(const std::string& id) const {
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return static_cast<int>(k);
  return -1;
}

FdsDevices read_fds_devices(const std::filesystem::path& path) {
  FdsDevices d;
  d.file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(d.file, 0, 0, "cannot be opened", "an FDS device file (CHID_devc.csv)");
  std::string line;
  int n = 0;
  auto header = [&](const char* first, const char* what) {
    if (!std::getline(in, line)) throw InputError(d.file, n + 1, 0, std::string("no ") + what + " row", "FDS's two header rows: units, then device IDs");
    ++n;
    auto f = io::split_fields(line, /*quotes=*/true);
    if (f.empty() || f[0] != first)
      throw InputError(d.file, n, 1, std::string("the ") + what + " row starts with '" + (f.empty() ? "" : f[0]) + "'",
                       std::string("'") + first + "', as FDS writes it");
    f.erase(f.begin());
    return f;
  };
  d.units = header("s", "units");
  d.ids = header("Time", "device ID");
  if (d.ids.size() != d.units.size())
    throw InputError(d.file, 2, 0, std::to_string(d.ids.size()) + " device IDs under " + std::to_string(d.units.size()) + " units", "one ID per unit");
  d.values.resize(d.ids.size());
  while (std::getline(in, line)) {
    ++n;
    if (clean(line).empty()) continue;
    const auto f = io::split_fields(line, /*quotes=*/true);
    if (f.size() != d.ids.size() + 1)
      throw InputError(d.file, n, 0, std::to_string(f.size()) + " fields", std::to_string(d.ids.size() + 1) + " (Time and each device)");
    double t = 0.0;
    if (!number(f[0], t)) throw InputError(d.file, n, 1, "Time '" + f[0] + "' is not a number", "a time in s");
    if (!d.time.empty() && !(t > d.time.back())) throw InputError(d.file, n, 1, "Time " + f[0] + " does not increase", "increasing times");
    d.time.push_back(t);
    for (std::size_t k = 0; k < d.ids.size(); ++k) {
      double v = 0.0;
      if (!number(f[k + 1], v))
        throw InputError(d.file, n, 0, "the value of " + d.ids[k] + " '" + f[k + 1] + "' is not a number", "a finite number");
      d.values[k].push_back(v);
    }
  }
  if (d.time.empty()) throw InputError(d.file, n, 0, "no data rows", "rows of Time and device values after the two header rows");
  return d;
}

std::vector<FdsDeviceMap> read_fds_map(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, 0, 0, "cannot be opened", "a device map (device,zone,quantity)");
  std::vector<FdsDeviceMap> out;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    const std::string c = clean(line);
    if (c.empty() || c.front() == '#') continue;
    const auto f = io::split_fields(line, /*quotes=*/true);
    if (!header) {
      if (f != std::vector<std::string>{"device", "zone", "quantity"})
        throw InputError(file, n, 1, "the header is '" + c + "'", "device,zone,quantity");
      header = true;
      continue;
    }
    if (f.size() != 3) throw InputError(file, n, 0, std::to_string(f.size()) + " fields", "3: device,zone,quantity");
    FdsDeviceMap m{f[0], f[1], FdsQuantity::Visibility, n};
    if (f[2] == "visibility") m.quantity = FdsQuantity::Visibility;
    else if (f[2] == "extinction") m.quantity = FdsQuantity::Extinction;
    else if (f[2] == "temperature") m.quantity = FdsQuantity::Temperature;
    else throw InputError(file, n, static_cast<int>(f[0].size() + f[1].size() + 3), "unknown quantity '" + f[2] + "'", "visibility, extinction or temperature");
    out.push_back(std::move(m));
  }
  if (!header) throw InputError(file, n, 0, "no header line", "device,zone,quantity");
  if (out.empty()) throw InputError(file, n, 0, "no device", "at least one line device,zone,quantity");
  return out;
}

std::vector<ZoneChange> convert_fds(const FdsDevices& d, const std::vector<FdsDeviceMap>& map, const std::string& map_file,
                                    const FdsConversion& o) {
  struct Source {
    int column;
    FdsQuantity quantity;
  };
  std::vector<std::string> zones;
  std::map<std::string, std::vector<Source>> sources;
  for (const auto& m : map) {
    const int k = d.index(m.device);
    if (k < 0) throw InputError(map_file, m.line, 1, "device " + m.device + " is not in " + d.file, "a device ID of the FDS file's second row");
    const std::string& units = d.units[static_cast<std::size_t>(k)];
    if (units != expected_units(m.quantity))
      throw InputError(map_file, m.line, 0, "device " + m.device + " is in '" + units + "'",
                       std::string("'") + expected_units(m.quantity) + "' for its quantity (is the map's quantity right?)");
    if (m.quantity == FdsQuantity::Temperature && !o.impassable_temperature_c)
      throw InputError(map_file, m.line, 0, "a temperature device and no temperature at which a zone becomes impassable",
                       "--impassable-temperature C (no default: the tenability limit is the study's choice)");
    if (!sources.count(m.zone)) zones.push_back(m.zone);
    sources[m.zone].push_back({k, m.quantity});
  }
  std::vector<ZoneChange> out;
  std::vector<std::optional<ZoneChange>> last(zones.size());
  for (std::size_t row = 0; row < d.time.size(); ++row)
    for (std::size_t z = 0; z < zones.size(); ++z) {
      double visibility = std::numeric_limits<double>::infinity(), temperature = -std::numeric_limits<double>::infinity();
      for (const Source& s : sources[zones[z]]) {
        const double v = d.values[static_cast<std::size_t>(s.column)][row];
        if (s.quantity == FdsQuantity::Visibility) visibility = std::min(visibility, v);
        else if (s.quantity == FdsQuantity::Extinction) visibility = std::min(visibility, v > 0.0 ? o.visibility_constant / v : visibility);
        else temperature = std::max(temperature, v);
      }
      ZoneChange c;
      c.t = d.time[row];
      c.zone = zones[z];
      if (o.impassable_temperature_c && temperature >= *o.impassable_temperature_c) c.state = ZoneState::Impassable;
      else if (visibility < o.clear_visibility_m) c.state = ZoneState::Slowed;
      if (c.state != ZoneState::Passable && visibility < o.clear_visibility_m) c.visibility_m = std::max(visibility, 1e-3);
      const auto& prev = last[z];
      const bool changed = !prev || prev->state != c.state ||
                           (c.state == ZoneState::Slowed && std::abs(c.visibility_m - prev->visibility_m) > o.visibility_step * prev->visibility_m);
      if (!changed) continue;
      last[z] = c;
      out.push_back(c);
    }
  return out;
}

void write_timeline(std::ostream& out, const std::vector<ZoneChange>& rows) {
  out << "t,area,state,speed_factor,visibility_m,water_depth_m\n";
  char buf[64];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%.6g", r.t);
    out << buf << ',' << r.zone << ',' << to_string(r.state) << ',';
    if (r.state == ZoneState::Slowed && r.speed_factor != 1.0) {
      std::snprintf(buf, sizeof buf, "%.6g", r.speed_factor);
      out << buf;
    }
    out << ',';
    if (std::isfinite(r.visibility_m)) {
      std::snprintf(buf, sizeof buf, "%.4g", r.visibility_m);
      out << buf;
    }
    out << ",\n";
  }
}

}  // namespace velos::hazard
