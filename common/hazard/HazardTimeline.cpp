#include "common/hazard/HazardTimeline.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>

#include "common/hazard/WadingSpeed.hpp"
#include "common/io/CsvFields.hpp"
#include "common/scene/SceneError.hpp"

namespace velos::hazard {

using scene::InputError;

const char* to_string(ZoneState s) {
  switch (s) {
    case ZoneState::Passable: return "passable";
    case ZoneState::Slowed: return "slowed";
    case ZoneState::Impassable: return "impassable";
  }
  return "?";
}

std::optional<ZoneState> zone_state_named(std::string_view name) {
  for (const ZoneState s : {ZoneState::Passable, ZoneState::Slowed, ZoneState::Impassable})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

namespace {

constexpr const char* kHeader = "t,area,state,speed_factor,visibility_m,water_depth_m";

// The 1-based column of field k of a line split on commas.
int column_of(const std::string& line, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < k; ++i) at = line.find(',', at) + 1;
  return static_cast<int>(at) + 1;
}

struct Reader {
  std::string file;
  std::string text;  // the current line
  int line{0};

  [[noreturn]] void fail(std::size_t field, const std::string& problem, const std::string& expected) const {
    throw InputError(file, line, column_of(text, field), problem, expected);
  }
  double number(const std::string& s, std::size_t field, const std::string& name) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v))
      fail(field, name + " '" + s + "' is not a finite number", "a number");
    return v;
  }
};

}  // namespace

std::vector<ZoneChange> load_timeline(const std::filesystem::path& path, const std::vector<std::string>& zones) {
  Reader r{path.string(), {}, 0};
  std::ifstream in(path);
  if (!in) throw InputError(r.file, 0, 0, "cannot be opened", "a readable hazard time table (" + std::string(kHeader) + ")");
  std::map<std::string, std::size_t> col;  // column name -> field index
  std::vector<ZoneChange> out;
  while (std::getline(in, r.text)) {
    ++r.line;
    const std::string stripped = io::trim_field(r.text);
    if (stripped.empty() || stripped.front() == '#') continue;
    const auto fields = io::split_fields(r.text);
    if (col.empty()) {
      for (std::size_t k = 0; k < fields.size(); ++k) {
        if (fields[k] != "t" && fields[k] != "area" && fields[k] != "state" && fields[k] != "speed_factor" &&
            fields[k] != "visibility_m" && fields[k] != "water_depth_m")
          r.fail(k, "unknown column '" + fields[k] + "'", std::string("the header ") + kHeader);
        if (!col.emplace(fields[k], k).second) r.fail(k, "column '" + fields[k] + "' twice", std::string("the header ") + kHeader);
      }
      for (const char* need : {"t", "area", "state"})
        if (!col.count(need)) r.fail(0, std::string("no column '") + need + "'", std::string("the header ") + kHeader);
      continue;
    }
    if (fields.size() != col.size())
      r.fail(std::min(fields.size(), col.size()), std::to_string(fields.size()) + " fields", std::to_string(col.size()) + " fields, as the header has");
    auto field = [&](const char* name) -> std::pair<std::string, std::size_t> {
      const auto it = col.find(name);
      return it == col.end() ? std::pair{std::string(), std::size_t{0}} : std::pair{fields[it->second], it->second};
    };
    ZoneChange c;
    c.line = r.line;
    const auto [t, t_at] = field("t");
    c.t = r.number(t, t_at, "t");
    if (c.t < 0.0) r.fail(t_at, "t " + t + " is negative", "a time in s from the start of the run, >= 0");
    const auto [zone, zone_at] = field("area");
    if (std::find(zones.begin(), zones.end(), zone) == zones.end()) {
      std::string names;
      for (const auto& z : zones) names += (names.empty() ? "" : ", ") + z;
      r.fail(zone_at, "no hazard zone '" + zone + "'", zones.empty() ? "hazards.zones in the scene" : "one of: " + names);
    }
    c.zone = zone;
    const auto [state, state_at] = field("state");
    if (const auto s = zone_state_named(state)) c.state = *s;
    else r.fail(state_at, "unknown state '" + state + "'", "passable, slowed or impassable");
    const auto [factor, factor_at] = field("speed_factor");
    if (!factor.empty()) {
      c.speed_factor = r.number(factor, factor_at, "speed_factor");
      if (!(c.speed_factor > 0.0 && c.speed_factor <= 1.0)) r.fail(factor_at, "speed_factor " + factor + " is out of range", "a factor in (0, 1]");
      if (c.state != ZoneState::Slowed && c.speed_factor != 1.0)
        r.fail(factor_at, "a speed factor below 1 for a " + state + " zone", "state slowed, or an empty speed_factor");
    }
    const auto [vis, vis_at] = field("visibility_m");
    if (!vis.empty()) {
      c.visibility_m = r.number(vis, vis_at, "visibility_m");
      if (c.visibility_m <= 0.0) r.fail(vis_at, "visibility_m " + vis + " is not positive", "a visibility in m, > 0");
      if (c.state == ZoneState::Passable) r.fail(vis_at, "a visibility for a passable zone", "state slowed for smoke (its speed follows the visibility)");
    }
    const auto [water, water_at] = field("water_depth_m");
    if (!water.empty()) {
      c.water_depth_m = r.number(water, water_at, "water_depth_m");
      if (c.water_depth_m < 0.0) r.fail(water_at, "water_depth_m " + water + " is negative", "a depth in m, >= 0");
      if (c.state == ZoneState::Passable && c.water_depth_m > 0.0)
        r.fail(water_at, "water in a passable zone", "state slowed for water (its speed follows the depth)");
      if (c.state == ZoneState::Slowed && c.water_depth_m > WadingSpeedLaw{}.deepest)
        r.fail(water_at, "a slowed zone under " + water + " m of water: walking is modelled to 0.9 m (docs/hazards.md)",
               "at most 0.9 m, or state impassable");
    }
    if (c.state == ZoneState::Slowed && factor.empty() && vis.empty() && !(c.water_depth_m > 0.0))
      r.fail(state_at, "a slowed zone without speed_factor, visibility_m or water_depth_m", "one of them, or more");
    out.push_back(std::move(c));
  }
  if (col.empty()) throw InputError(r.file, r.line, 0, "no header line", std::string("the header ") + kHeader);
  std::stable_sort(out.begin(), out.end(), [](const ZoneChange& a, const ZoneChange& b) { return a.t < b.t; });
  return out;
}

}  // namespace velos::hazard
