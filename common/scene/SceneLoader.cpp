#include "common/scene/SceneLoader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/hazard/FloodingWater.hpp"
#include "common/io/CsvReader.hpp"
#include "common/nav/Polygon.hpp"
#include "common/scene/YamlReader.hpp"

namespace velos::scene {

namespace fs = std::filesystem;
constexpr int kSchemaVersion = 1;
constexpr double kDeg = std::numbers::pi / 180.0;

fs::path scene_file(const fs::path& path) { return fs::is_directory(path) ? path / "scene.yaml" : path; }

namespace {

Where where_of(const YamlReader& r, const YAML::Node& n) {
  const auto [l, c] = r.where(n);
  return {l, c};
}

/// Case overrides replace scalars and lists, and merge mappings key by key.
void merge_into(YAML::Node base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    YAML::Node b = base[key];
    if (b && b.IsMap() && kv.second.IsMap()) merge_into(b, kv.second);
    else base[key] = kv.second;
  }
}

void apply_override(YAML::Node root, const std::string& text, YamlReader& reader) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + text, 0, 0, "not of the form KEY=VALUE", "a key path like simulation.dt and a value, e.g. simulation.dt=0.025");
  std::string key = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + text, 0, 0, "the value is not valid YAML: " + e.msg, "a YAML value");
  }
  // Shorthand for the keys of `simulation`: --set dt=0.025.
  if (key == "dt" || key == "duration" || key == "seed" || key == "sample_interval" || key == "body_radius" ||
      key == "speed_density" || key == "stair_flow")
    key = "simulation." + key;
  std::vector<std::string> parts;
  for (std::size_t a = 0; a <= key.size();) {
    const auto b = key.find('.', a);
    parts.push_back(key.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  YAML::Node node = root;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const std::string& p = parts[k];
    if (node.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(p.c_str(), &end, 10);
      if (*end || idx < 0 || static_cast<std::size_t>(idx) >= node.size())
        throw InputError("--set " + text, 0, 0, "'" + p + "' is not an index of the list at that path", "an index 0.." + std::to_string(node.size() - 1));
      node.reset(node[static_cast<std::size_t>(idx)]);
    } else {
      if (!node[p]) node[p] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[p]);
    }
  }
  if (node.IsSequence()) {
    char* end = nullptr;
    const long idx = std::strtol(parts.back().c_str(), &end, 10);
    if (*end || idx < 0 || static_cast<std::size_t>(idx) >= node.size())
      throw InputError("--set " + text, 0, 0, "'" + parts.back() + "' is not an index of the list at that path", "an existing index");
    node[static_cast<std::size_t>(idx)] = value;
  } else {
    node[parts.back()] = value;
  }
  reader.add_override(value, text);
}

void read_simulation(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_map(n, {"dt", "duration", "seed", "sample_interval", "body_radius", "speed_density", "stair_flow"}, "simulation");
  if (auto v = n["dt"]) s.dt = r.number_in(v, "simulation.dt", 1e-4, 1.0);
  if (auto v = n["duration"]) s.duration = r.number_in(v, "simulation.duration", 0.0, 1e6);
  if (auto v = n["seed"])
    s.seed = static_cast<std::uint64_t>(r.integer_in(v, "simulation.seed", 0, std::numeric_limits<long long>::max()));
  if (auto v = n["sample_interval"]) s.sample_interval = r.number_in(v, "simulation.sample_interval", 1e-3, 1e3);
  if (auto v = n["body_radius"]) s.body_radius = r.number_in(v, "simulation.body_radius", 0.0, 0.5);
  if (auto v = n["speed_density"]) s.speed_density = r.boolean(v, "simulation.speed_density");
  if (auto v = n["stair_flow"]) s.stair_flow = r.boolean(v, "simulation.stair_flow");
}

void read_geometry(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_map(n, {"units", "up", "navmesh", "wall_field_resolution", "wall_height", "decks"}, "geometry");
  if (auto v = n["units"]) {
    const std::string u = r.text(v, "geometry.units");
    if (u == "m") s.geometry.scale = 1.0;
    else if (u == "mm") s.geometry.scale = 1e-3;
    else if (u == "cm") s.geometry.scale = 1e-2;
    else r.fail(v, "unknown units '" + u + "'", "m, cm or mm");
  }
  if (auto v = n["up"]) {
    const std::string u = r.text(v, "geometry.up");
    if (u == "z") s.geometry.up = nav::UpAxis::Z;
    else if (u == "y") s.geometry.up = nav::UpAxis::Y;
    else r.fail(v, "unknown up axis '" + u + "'", "z or y");
  }
  if (auto v = n["wall_height"]) s.geometry.wall_height = r.number_in(v, "geometry.wall_height", 0.1, 20.0);
  if (auto v = n["wall_field_resolution"]) s.geometry.wall_field_resolution = r.number_in(v, "geometry.wall_field_resolution", 0.02, 1.0);
  if (auto m = n["navmesh"]) {
    r.expect_map(m, {"cell_size", "cell_height", "agent_radius", "agent_height", "max_climb", "max_slope_deg"}, "geometry.navmesh");
    auto& p = s.geometry.navmesh;
    if (auto v = m["cell_size"]) p.cell_size = r.number_in(v, "navmesh.cell_size", 0.02, 1.0);
    if (auto v = m["cell_height"]) p.cell_height = r.number_in(v, "navmesh.cell_height", 0.01, 1.0);
    if (auto v = m["agent_radius"]) p.agent_radius = r.number_in(v, "navmesh.agent_radius", 0.0, 2.0);
    if (auto v = m["agent_height"]) p.agent_height = r.number_in(v, "navmesh.agent_height", 0.5, 5.0);
    if (auto v = m["max_climb"]) p.max_climb = r.number_in(v, "navmesh.max_climb", 0.0, 2.0);
    if (auto v = m["max_slope_deg"]) p.max_slope_deg = r.number_in(v, "navmesh.max_slope_deg", 1.0, 89.0);
  }
  const YAML::Node decks = r.child(n, "decks", true);
  r.expect_sequence(decks, "geometry.decks");
  for (const auto& d : decks) {
    r.expect_map(d, {"id", "name", "mesh", "z"}, "a deck");
    DeckSpec deck;
    deck.id = static_cast<std::uint16_t>(r.integer_in(r.child(d, "id", true), "deck id", 0, 65534));
    if (auto v = d["name"]) deck.name = r.text(v, "deck name");
    deck.mesh = r.existing_file(r.child(d, "mesh", true), "deck mesh");
    deck.z = r.number_in(r.child(d, "z", true), "deck z", -100.0, 200.0);
    deck.where = where_of(r, d);
    for (const auto& other : s.geometry.decks)
      if (other.id == deck.id) r.fail(d, "deck id " + std::to_string(deck.id) + " given twice", "unique deck ids");
    s.geometry.decks.push_back(std::move(deck));
  }
  if (s.geometry.decks.empty()) r.fail(decks, "no decks", "at least one deck");
}

std::uint16_t known_deck(const YamlReader& r, const Scene& s, const YAML::Node& n, const std::string& what) {
  const auto id = static_cast<std::uint16_t>(r.integer_in(n, what, 0, 65534));
  for (const auto& d : s.geometry.decks)
    if (d.id == id) return id;
  r.fail(n, what + " " + std::to_string(id) + " is not a deck of the geometry", "the id of a deck under geometry.decks");
}

std::vector<Vec2> polygon(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  r.expect_sequence(n, what);
  std::vector<Vec2> out;
  for (const auto& p : n) out.push_back(r.point2(p, what + " vertex"));
  if (out.size() < 3) r.fail(n, what + " has fewer than 3 vertices", "a polygon [[x, y], ...] in m");
  return out;
}

void read_topology(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_map(n, {"points", "areas", "doors", "stairs"}, "topology");
  if (const YAML::Node pts = n["points"]) {
    if (!pts.IsMap()) r.fail(pts, "topology.points is not a mapping", "name: {deck: ID, at: [x, y]}");
    for (const auto& kv : pts) {
      const std::string name = kv.first.as<std::string>();
      r.expect_map(kv.second, {"deck", "at"}, "point " + name);
      NamedPoint p;
      p.deck = known_deck(r, s, r.child(kv.second, "deck", true), "point " + name + " deck");
      const YAML::Node at = r.child(kv.second, "at", true);
      p.at = r.point2(at, "point " + name);
      p.where = where_of(r, at);
      s.points[name] = p;
    }
  }
  if (const YAML::Node areas = n["areas"]) {
    r.expect_sequence(areas, "topology.areas");
    for (const auto& a : areas) {
      r.expect_map(a, {"name", "kind", "deck", "polygon"}, "an area");
      nav::Area area;
      area.name = r.text(r.child(a, "name", true), "area name");
      const YAML::Node kind = r.child(a, "kind", true);
      const std::string k = r.text(kind, "area kind");
      if (k == "room") area.kind = nav::AreaKind::Room;
      else if (k == "exit") area.kind = nav::AreaKind::Exit;
      else if (k == "assembly") area.kind = nav::AreaKind::AssemblyStation;
      else if (k == "measurement") area.kind = nav::AreaKind::Measurement;
      else r.fail(kind, "unknown area kind '" + k + "'", "room, exit, assembly or measurement");
      area.deck = known_deck(r, s, r.child(a, "deck", true), "area deck");
      area.polygon = polygon(r, r.child(a, "polygon", true), "area " + area.name);
      s.topology.areas.push_back(std::move(area));
    }
  }
  if (const YAML::Node doors = n["doors"]) {
    r.expect_sequence(doors, "topology.doors");
    for (const auto& d : doors) {
      r.expect_map(d, {"name", "deck", "min", "max", "open"}, "a door");
      nav::Door door;
      door.name = r.text(r.child(d, "name", true), "door name");
      door.deck = known_deck(r, s, r.child(d, "deck", true), "door deck");
      door.min = r.point2(r.child(d, "min", true), "door min");
      door.max = r.point2(r.child(d, "max", true), "door max");
      if (!(door.min.array() < door.max.array()).all()) r.fail(d, "door " + door.name + " has min not below max", "min < max in x and y");
      if (auto v = d["open"]) door.open = r.boolean(v, "door open");
      s.topology.doors.push_back(std::move(door));
    }
  }
  if (const YAML::Node stairs = n["stairs"]) {
    r.expect_sequence(stairs, "topology.stairs");
    for (const auto& st : stairs) {
      r.expect_map(st, {"name", "lower", "upper", "length", "width"}, "a stair");
      nav::Stair stair;
      stair.name = r.text(r.child(st, "name", true), "stair name");
      for (auto [key, deck, at] : {std::tuple{"lower", &stair.lower_deck, &stair.lower}, std::tuple{"upper", &stair.upper_deck, &stair.upper}}) {
        const YAML::Node end = r.child(st, key, true);
        r.expect_map(end, {"deck", "at"}, std::string("stair ") + key + " landing");
        *deck = known_deck(r, s, r.child(end, "deck", true), "stair landing deck");
        *at = r.point2(r.child(end, "at", true), "stair landing");
      }
      stair.length = r.number_in(r.child(st, "length", true), "stair length", 0.1, 200.0);
      if (auto v = st["width"]) stair.width = r.number_in(v, "stair width", 0.3, 20.0);
      s.topology.stairs.push_back(std::move(stair));
    }
  }
}

crowd::Mind read_mind(const YamlReader& r, const YAML::Node& n) {
  crowd::Mind mind;
  r.expect_map(n, {"relaxation_time", "arrival_radius", "behaviours"}, "a mind");
  if (auto v = n["relaxation_time"]) mind.relaxation_time = r.number_in(v, "mind relaxation_time", 0.01, 10.0);
  if (auto v = n["arrival_radius"]) mind.arrival_radius = r.number_in(v, "mind arrival_radius", 0.01, 100.0);
  const YAML::Node list = r.child(n, "behaviours", true);
  r.expect_sequence(list, "mind behaviours");
  for (const auto& b : list) {
    r.expect_map(b, {"kind", "weight", "radius", "distance", "jitter", "angle", "offset", "point"}, "a behaviour");
    crowd::WeightedBehaviour wb;
    const YAML::Node kind = r.child(b, "kind", true);
    if (!crowd::parse_behaviour_kind(r.text(kind, "behaviour kind"), wb.kind))
      r.fail(kind, "unknown behaviour '" + kind.Scalar() + "'", "a behaviour of docs/scene-format.md (seek, arrive, separation, path_following, ...)");
    if (auto v = b["weight"]) wb.weight = r.number_in(v, "behaviour weight", 0.0, 1e3);
    if (auto v = b["radius"]) wb.params.radius = r.number_in(v, "behaviour radius", 1e-3, 1e3);
    if (auto v = b["distance"]) wb.params.distance = r.number_in(v, "behaviour distance", 0.0, 1e3);
    if (auto v = b["jitter"]) wb.params.jitter = r.number_in(v, "behaviour jitter", 0.0, 100.0);
    if (auto v = b["angle"]) wb.params.angle = r.number_in(v, "behaviour angle", 0.0, 3.1416);
    if (auto v = b["offset"]) wb.params.offset = r.point2(v, "behaviour offset");
    if (auto v = b["point"]) wb.params.point = r.point2(v, "behaviour point");
    mind.behaviours.push_back(wb);
  }
  return mind;
}

void read_minds(const YamlReader& r, const YAML::Node& n, Scene& s) {
  if (!n.IsMap()) r.fail(n, "minds is not a mapping", "name: {behaviours: [...]}");
  for (const auto& kv : n) s.minds[kv.first.as<std::string>()] = read_mind(r, kv.second);
  if (!s.minds.count("default")) r.fail(n, "no mind named 'default'", "a mind named default (the populations' unless they name another)");
}

bool names_a_place(const Scene& s, const std::string& name) {
  if (s.points.count(name)) return true;
  for (const auto& a : s.topology.areas)
    if (a.name == name) return true;
  return false;
}

void read_hazards(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_map(n, {"zones", "timeline", "avoid_visibility_m", "flooding"}, "hazards");
  if (auto v = n["flooding"]) {
    s.hazards.flooding = r.existing_file(v, "hazards.flooding");
    const io::CsvColumns c = io::read_csv_columns(s.hazards.flooding, {"t", "heel_deg", "trim_deg"}, {}, "t,heel_deg,trim_deg");
    io::require_increasing(c, "t");
    std::vector<std::pair<double, double>> heel, trim;
    for (std::size_t k = 0; k < c.rows(); ++k) {
      const double t = c.column("t")[k], h = c.column("heel_deg")[k], p = c.column("trim_deg")[k];
      if (t < 0.0) throw InputError(c.file, c.lines[k], 1, "t is negative", "s from the start of the run, >= 0");
      if (std::abs(h) > 30.0 || std::abs(p) > 10.0)
        throw InputError(c.file, c.lines[k], 0, "a heel of " + std::to_string(h) + " deg or a trim of " + std::to_string(p) + " deg",
                         "|heel| <= 30 deg and |trim| <= 10 deg (small-angle flooding; beyond, the ship is lost)");
      heel.emplace_back(t, h * std::numbers::pi / 180.0);
      trim.emplace_back(t, p * std::numbers::pi / 180.0);
    }
    s.hazards.heel = PiecewiseLinear(std::move(heel));
    s.hazards.trim = PiecewiseLinear(std::move(trim));
  }
  if (!n["zones"] && !n["flooding"]) r.fail(n, "hazards has neither zones nor flooding", "zones: [...], flooding: FILE, or both");
  if (auto v = n["avoid_visibility_m"]) s.hazards.avoid_visibility_m = r.number_in(v, "hazards.avoid_visibility_m", 0.0, 100.0);
  s.hazards.where = where_of(r, n);
  const YAML::Node zones = n["zones"] ? n["zones"] : YAML::Node(YAML::NodeType::Sequence);
  r.expect_sequence(zones, "hazards.zones");
  for (const auto& z : zones) {
    r.expect_map(z, {"name", "deck", "min", "max", "polygon", "area"}, "a hazard zone");
    HazardZone zone;
    zone.name = r.text(r.child(z, "name", true), "hazard zone name");
    if (zone.name.empty() || zone.name.find_first_of(",\"'\r\n") != std::string::npos)
      r.fail(z["name"], "hazard zone name '" + zone.name + "' is empty or has a comma, a quote or a line break",
             "a name that can be a column of the time table and of the batch's CSV files");
    for (const auto& d : s.topology.doors)
      if (d.name == zone.name) r.fail(z, "hazard zone " + zone.name + " has the name of a door or of another zone", "a name of its own");
    // Its shape: a box (min, max), a convex polygon, or a named area of the topology.
    const int shapes = (z["min"] || z["max"] ? 1 : 0) + (z["polygon"] ? 1 : 0) + (z["area"] ? 1 : 0);
    if (shapes != 1)
      r.fail(z, "hazard zone " + zone.name + (shapes ? " has more than one shape" : " has no shape"),
             "one of: min and max (a box), polygon: [[x, y], ...] (convex), area: NAME (a convex area of the topology)");
    if (auto a = z["area"]) {
      const std::string name = r.text(a, "hazard zone area");
      const auto it = std::find_if(s.topology.areas.begin(), s.topology.areas.end(), [&](const nav::Area& x) { return x.name == name; });
      if (it == s.topology.areas.end()) r.fail(a, "no area '" + name + "' in topology.areas", "the name of an area of the scene");
      if (z["deck"] && known_deck(r, s, z["deck"], "hazard zone deck") != it->deck)
        r.fail(z["deck"], "hazard zone " + zone.name + " is on another deck than area " + name, "the area's deck, or no deck");
      zone.deck = it->deck;
      zone.outline = it->polygon;
    } else {
      zone.deck = known_deck(r, s, r.child(z, "deck", true), "hazard zone deck");
      if (auto p = z["polygon"]) {
        zone.outline = polygon(r, p, "hazard zone " + zone.name + " polygon");
      } else {
        zone.min = r.point2(r.child(z, "min", true), "hazard zone min");
        zone.max = r.point2(r.child(z, "max", true), "hazard zone max");
        if (!(zone.min.array() < zone.max.array()).all()) r.fail(z, "hazard zone " + zone.name + " has min not below max", "min < max in x and y");
      }
    }
    if (!zone.outline.empty()) {
      // Checked for convexity once repeated and in-line vertices are gone (an area's outline may
      // have a vertex in the middle of an edge, or close on its first vertex).
      zone.outline = nav::simplified_outline(zone.outline);
      if (!nav::polygon_convex(zone.outline))
        r.fail(z, "hazard zone " + zone.name + (z["area"] ? "'s area is not convex" : "'s polygon is not convex"),
               "a convex polygon (split a concave one into convex zones)");
      if (nav::polygon_area(zone.outline) < 0) std::reverse(zone.outline.begin(), zone.outline.end());
      zone.min = zone.max = zone.outline[0];
      for (const Vec2& p : zone.outline) {
        zone.min = zone.min.cwiseMin(p);
        zone.max = zone.max.cwiseMax(p);
      }
    }
    s.topology.doors.push_back(nav::Door{zone.name, zone.deck, zone.min, zone.max, true, zone.outline});
    s.hazards.zones.push_back(std::move(zone));
  }
  std::vector<std::string> names;
  for (const auto& zone : s.hazards.zones) names.push_back(zone.name);
  if (auto v = n["timeline"]) {
    s.hazards.timeline = r.existing_file(v, "hazards.timeline");
    s.hazards.changes = hazard::load_timeline(s.hazards.timeline, names);
  }
  // The rooms a flooding fills: its water-depth columns become rows of their zones' time table.
  if (!s.hazards.flooding.empty()) {
    std::vector<hazard::ZoneChange> water = hazard::flooding_water_rows(s.hazards.flooding, names);
    for (const auto& w : water)
      for (const auto& c : s.hazards.changes)
        if (c.zone == w.zone)
          throw InputError(s.hazards.flooding.string(), w.line, 0, "zone " + w.zone + " has rows in hazards.timeline too",
                           "one source per zone: the time table or the flooding's water depths");
    s.hazards.changes.insert(s.hazards.changes.end(), water.begin(), water.end());
    std::stable_sort(s.hazards.changes.begin(), s.hazards.changes.end(),
                     [](const hazard::ZoneChange& a, const hazard::ZoneChange& b) { return a.t < b.t; });
  }
}

void read_populations(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_sequence(n, "populations");
  for (const auto& p : n) {
    r.expect_map(p, {"name", "count", "start", "spread", "target", "speed", "demographics", "max_force", "response",
                     "family_size", "crew", "mind", "fallback_targets"}, "a population");
    Population pop;
    pop.where = where_of(r, p);
    pop.name = r.text(r.child(p, "name", true), "population name");
    pop.count = static_cast<int>(r.integer_in(r.child(p, "count", true), "population count", 0, 10'000'000));
    for (auto [key, field] : {std::pair{"start", &pop.start}, std::pair{"target", &pop.target}}) {
      const YAML::Node v = r.child(p, key, true);
      *field = r.text(v, std::string("population ") + key);
      if (!names_a_place(s, *field)) r.fail(v, "unknown point or area '" + *field + "'", "the name of a point or an area under topology");
      if (std::string(key) == "target") pop.target_where = where_of(r, v);
    }
    if (auto fb = p["fallback_targets"]) {
      r.expect_sequence(fb, "population fallback_targets");
      for (const auto& v : fb) {
        const std::string name = r.text(v, "population fallback target");
        if (!names_a_place(s, name)) r.fail(v, "unknown point or area '" + name + "'", "the name of a point or an area under topology");
        pop.fallback_targets.push_back(name);
      }
    }
    if (auto v = p["spread"]) pop.spread = r.number_in(v, "population spread", 0.0, 1e3);
    if (auto v = p["max_force"]) pop.max_force = r.number_in(v, "population max_force", 1e-3, 1e3);
    if (auto v = p["demographics"]) pop.demographics = r.boolean(v, "population demographics");
    if (auto speed = p["speed"]) {
      r.expect_map(speed, {"min", "max"}, "population speed");
      pop.speed_min = r.number_in(r.child(speed, "min", true), "speed min", 0.01, 10.0);
      pop.speed_max = r.number_in(r.child(speed, "max", true), "speed max", 0.01, 10.0);
      if (pop.speed_max < pop.speed_min) r.fail(speed, "speed max is below speed min", "min <= max, m/s");
      if (!p["demographics"]) pop.demographics = false;
    } else if (!pop.demographics) {
      r.fail(p, "population " + pop.name + " has demographics: false and no speed", "speed: {min, max} in m/s");
    }
    if (auto resp = p["response"]) {
      r.expect_map(resp, {"fixed", "uniform", "distribution"}, "population response");
      if (auto v = resp["fixed"]) {
        pop.response.kind = ResponseSpec::Kind::Fixed;
        pop.response.a = r.number_in(v, "response fixed", 0.0, 1e5);
      } else if (auto u = resp["uniform"]) {
        const Vec2 ab = r.point2(u, "response uniform");
        if (!(ab.x() >= 0 && ab.x() <= ab.y())) r.fail(u, "response uniform range is not [min, max] with 0 <= min <= max", "[min, max] in s");
        pop.response.kind = ResponseSpec::Kind::Uniform;
        pop.response.a = ab.x();
        pop.response.b = ab.y();
      } else if (auto d = resp["distribution"]) {
        pop.response.kind = ResponseSpec::Kind::Distribution;
        pop.response.distribution = r.text(d, "response distribution");
      } else {
        r.fail(resp, "response gives no time", "one of fixed, uniform, distribution");
      }
    }
    if (auto v = p["family_size"]) pop.family_size = static_cast<int>(r.integer_in(v, "family_size", 1, 20));
    if (auto v = p["crew"]) pop.crew = static_cast<int>(r.integer_in(v, "crew", 0, 1000));
    if (auto v = p["mind"]) {
      pop.mind = r.text(v, "population mind");
      if (!s.minds.count(pop.mind)) r.fail(v, "unknown mind '" + pop.mind + "'", "the name of a mind under minds");
    }
    s.populations.push_back(std::move(pop));
  }
}

PiecewiseLinear table(const YamlReader& r, const YAML::Node& n, const std::string& what, double x_scale) {
  r.expect_sequence(n, what);
  std::vector<std::pair<double, double>> pts;
  for (const auto& p : n) {
    const Vec2 xy = r.point2(p, what + " point");
    if (!pts.empty() && !(xy.x() * x_scale > pts.back().first)) r.fail(p, what + ": x does not increase", "points sorted by strictly increasing x");
    pts.emplace_back(xy.x() * x_scale, xy.y());
  }
  if (pts.empty()) r.fail(n, what + " is empty", "at least one [x, y] point");
  return PiecewiseLinear(std::move(pts));
}

void read_motion(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_map(n, {"source", "file", "rao", "ulen", "spectrum", "hs", "tp", "gamma", "heading_deg", "components",
                   "record_duration", "sea_seed", "smoothing", "sensor", "random_start", "effects", "tipping", "inclination"},
               "ship_motion");
  MotionSpec& m = s.motion;
  const YAML::Node source = r.child(n, "source", true);
  const std::string src = r.text(source, "ship_motion.source");
  if (src == "none") m.source = MotionSourceKind::None;
  else if (src == "history") m.source = MotionSourceKind::History;
  else if (src == "rao") m.source = MotionSourceKind::Rao;
  else if (src == "accelerometer") m.source = MotionSourceKind::Accelerometer;
  else r.fail(source, "unknown motion source '" + src + "'", "none, history, rao or accelerometer");
  if (m.source == MotionSourceKind::History || m.source == MotionSourceKind::Accelerometer) {
    m.file = r.existing_file(r.child(n, "file", true), "ship_motion.file");
    m.random_start = false;
  }
  if (m.source == MotionSourceKind::Rao) {
    m.file = r.existing_file(r.child(n, "rao", true), "ship_motion.rao");
    const YAML::Node spec = r.child(n, "spectrum", true);
    if (!ship::parse_spectrum_kind(r.text(spec, "ship_motion.spectrum"), m.spectrum.kind)) r.fail(spec, "unknown spectrum '" + spec.Scalar() + "'", "jonswap or pm");
    m.spectrum.hs = r.number_in(r.child(n, "hs", true), "ship_motion.hs", 0.01, 30.0);
    m.spectrum.tp = r.number_in(r.child(n, "tp", true), "ship_motion.tp", 1.0, 40.0);
    if (auto v = n["gamma"]) m.spectrum.gamma = r.number_in(v, "ship_motion.gamma", 1.0, 20.0);
    m.heading_deg = r.number(r.child(n, "heading_deg", true), "ship_motion.heading_deg");
    if (auto v = n["ulen"]) m.ulen = r.number_in(v, "ship_motion.ulen", 1e-3, 1e4);
    if (auto v = n["components"]) m.components = static_cast<int>(r.integer_in(v, "ship_motion.components", 200, 100000));
    if (auto v = n["record_duration"]) m.record_duration = r.number_in(v, "ship_motion.record_duration", 10.0, 1e6);
    if (auto v = n["sea_seed"]) m.sea_seed = static_cast<std::uint64_t>(r.integer_in(v, "ship_motion.sea_seed", 0, std::numeric_limits<long long>::max()));
  }
  if (auto v = n["smoothing"]) m.smoothing = r.number_in(v, "ship_motion.smoothing", 0.0, 100.0);
  if (auto v = n["sensor"]) m.sensor = r.point3(v, "ship_motion.sensor");
  if (auto v = n["random_start"]) m.random_start = r.boolean(v, "ship_motion.random_start");
  if (auto fx = n["effects"]) {
    const std::string e = r.text(fx, "ship_motion.effects");
    if (e == "none") m.effects.inclination = m.effects.tipping = false;
    else if (e == "inclination") { m.effects.inclination = true; m.effects.tipping = false; }
    else if (e == "tipping") { m.effects.inclination = false; m.effects.tipping = true; }
    else if (e == "both") m.effects.inclination = m.effects.tipping = true;
    else r.fail(fx, "unknown effects '" + e + "'", "none, inclination, tipping or both");
  }
  if (auto t = n["tipping"]) {
    r.expect_map(t, {"h", "l_over_h", "d_over_h", "lat_slow", "lat_stop", "lon_slow", "lon_stop", "recovery_time",
                     "wander_weight", "avoidance_weight", "separation_weight", "wander_radius", "wander_distance", "separation_radius"},
                 "ship_motion.tipping");
    auto& tm = m.effects.tipping_model;
    if (auto v = t["h"]) tm.person.h = r.number_in(v, "tipping.h", 0.1, 3.0);
    if (auto v = t["l_over_h"]) tm.person.l_over_h = r.number_in(v, "tipping.l_over_h", 0.01, 2.0);
    if (auto v = t["d_over_h"]) tm.person.d_over_h = r.number_in(v, "tipping.d_over_h", 0.01, 2.0);
    if (auto v = t["lat_slow"]) tm.lat_slow = r.number_in(v, "tipping.lat_slow", 0.0, 2.0);
    if (auto v = t["lat_stop"]) tm.lat_stop = r.number_in(v, "tipping.lat_stop", 0.0, 2.0);
    if (auto v = t["lon_slow"]) tm.lon_slow = r.number_in(v, "tipping.lon_slow", 0.0, 2.0);
    if (auto v = t["lon_stop"]) tm.lon_stop = r.number_in(v, "tipping.lon_stop", 0.0, 2.0);
    if (auto v = t["recovery_time"]) tm.recovery_time = r.number_in(v, "tipping.recovery_time", 0.0, 60.0);
    if (!(tm.lat_slow < tm.lat_stop)) r.fail(t, "tipping lat_slow is not below lat_stop", "lat_slow < lat_stop");
    if (!(tm.lon_slow < tm.lon_stop)) r.fail(t, "tipping lon_slow is not below lon_stop", "lon_slow < lon_stop");
    for (auto [key, f] : {std::pair{"wander_weight", &tm.wander_weight}, std::pair{"avoidance_weight", &tm.avoidance_weight},
                          std::pair{"separation_weight", &tm.separation_weight}, std::pair{"wander_radius", &tm.wander_radius},
                          std::pair{"wander_distance", &tm.wander_distance}, std::pair{"separation_radius", &tm.separation_radius}})
      if (auto v = t[key]) *f = table(r, v, std::string("tipping.") + key, 1.0);
  }
  if (auto inc = n["inclination"]) {
    r.expect_map(inc, {"phi_low_deg", "phi_high_deg", "lambda"}, "ship_motion.inclination");
    auto& im = m.effects.inclination_model;
    if (auto v = inc["phi_low_deg"]) im.phi_low = r.number_in(v, "inclination.phi_low_deg", 0.0, 90.0) * kDeg;
    if (auto v = inc["phi_high_deg"]) im.phi_high = r.number_in(v, "inclination.phi_high_deg", 0.0, 90.0) * kDeg;
    if (!(im.phi_low < im.phi_high)) r.fail(inc, "inclination phi_low_deg is not below phi_high_deg", "phi_low_deg < phi_high_deg");
    if (auto v = inc["lambda"]) im.lambda = table(r, v, "inclination.lambda", kDeg);
  }
  if (m.source == MotionSourceKind::None && (m.effects.inclination || m.effects.tipping) && s.hazards.flooding.empty())
    r.fail(n, "ship-motion effects without a motion source", "a source other than none, hazards.flooding, or effects: none");
}

void read_cameras(const YamlReader& r, const YAML::Node& n, Scene& s) {
  if (!n.IsMap()) r.fail(n, "cameras is not a mapping", "NAME: {position: [x, y, z], target: [x, y, z], fov_deg: F, frame: world|ship}");
  for (const auto& kv : n) {
    CameraSpec c;
    c.name = kv.first.as<std::string>();
    const std::string what = "camera " + c.name;
    if (c.name == "overview" || c.name == "top" || c.name.rfind("top:", 0) == 0 || c.name == "ship" || c.name.rfind("follow", 0) == 0)
      r.fail(kv.first, "camera name '" + c.name + "' is a built-in camera's", "another name than overview, top, top:..., ship or follow...");
    for (const auto& other : s.cameras)
      if (other.name == c.name) r.fail(kv.first, "camera " + c.name + " given twice", "unique camera names");
    r.expect_map(kv.second, {"position", "target", "fov_deg", "frame"}, what);
    c.position = r.point3(r.child(kv.second, "position", true), what + " position");
    c.target = r.point3(r.child(kv.second, "target", true), what + " target");
    if ((c.target - c.position).norm() < 1e-3) r.fail(kv.second, what + " looks at its own position", "a target away from the position");
    if (auto v = kv.second["fov_deg"]) c.fov_deg = r.number_in(v, what + " fov_deg", 5.0, 150.0);
    if (auto v = kv.second["frame"]) {
      const std::string f = r.text(v, what + " frame");
      if (f == "ship") c.ship_fixed = true;
      else if (f != "world") r.fail(v, "unknown frame '" + f + "'", "world or ship");
    }
    c.where = where_of(r, kv.second);
    s.cameras.push_back(std::move(c));
  }
}

void read_imo_simplified(const YamlReader& r, const YAML::Node& n, Scene& s) {
  r.expect_map(n, {"case", "gamma_delta", "embarkation_launching_min", "allowed_min", "route"}, "imo_simplified");
  analysis::SimplifiedInput in;
  if (auto v = n["case"]) {
    const std::string c = r.text(v, "imo_simplified.case");
    if (c == "night") in.night = true;
    else if (c != "day") r.fail(v, "unknown case '" + c + "'", "day or night");
  }
  if (auto v = n["gamma_delta"]) in.gamma_delta = r.number_in(v, "imo_simplified.gamma_delta", 1.0, 10.0);
  if (auto v = n["embarkation_launching_min"]) in.embark_launch_s = 60.0 * r.number_in(v, "imo_simplified.embarkation_launching_min", 0.0, 300.0);
  if (auto v = n["allowed_min"]) in.allowed_s = 60.0 * r.number_in(v, "imo_simplified.allowed_min", 1.0, 600.0);
  const YAML::Node route = r.child(n, "route", true);
  r.expect_sequence(route, "imo_simplified.route");
  for (const auto& seg : route) {
    r.expect_map(seg, {"name", "kind", "width", "length", "persons"}, "a route segment");
    analysis::RouteSegment rs;
    rs.name = r.text(r.child(seg, "name", true), "segment name");
    const YAML::Node kind = r.child(seg, "kind", true);
    const std::string k = r.text(kind, "segment kind");
    if (k == "corridor") rs.kind = analysis::SegmentKind::Corridor;
    else if (k == "door") rs.kind = analysis::SegmentKind::Door;
    else if (k == "stairs_down") rs.kind = analysis::SegmentKind::StairsDown;
    else if (k == "stairs_up") rs.kind = analysis::SegmentKind::StairsUp;
    else r.fail(kind, "unknown segment kind '" + k + "'", "corridor, door, stairs_down or stairs_up");
    rs.width = r.number_in(r.child(seg, "width", true), "segment width", 0.1, 100.0);
    if (rs.kind != analysis::SegmentKind::Door) rs.length = r.number_in(r.child(seg, "length", true), "segment length", 0.0, 1e4);
    rs.persons = static_cast<int>(r.integer_in(r.child(seg, "persons", true), "segment persons", 0, 1'000'000));
    in.route.push_back(rs);
  }
  s.imo_simplified = in;
}

}  // namespace

Scene load_scene(const fs::path& path, const std::string& case_name, const std::vector<std::string>& overrides) {
  const fs::path file = scene_file(path);
  YamlReader r(file.string());
  if (!fs::exists(file)) throw InputError(file.string(), 0, 0, "no such file", "a scene file, or a folder holding scene.yaml");

  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(file.string(), e.mark.line + 1, e.mark.column + 1, "not valid YAML: " + e.msg, "a YAML document");
  } catch (const YAML::BadFile&) {
    throw InputError(file.string(), 0, 0, "cannot be read", "a readable scene file");
  }
  if (!root || root.IsNull()) throw InputError(file.string(), 1, 1, "the file is empty", "a scene (see docs/scene-format.md)");
  if (!root.IsMap()) r.fail(root, "the scene is not a mapping", "a scene (see docs/scene-format.md)");
  const YAML::Node version = r.child(root, "velos_scene", true);
  if (r.integer_in(version, "velos_scene", 0, 1000) != kSchemaVersion)
    r.fail(version, "scene schema version " + version.Scalar() + " is not supported", "velos_scene: 1");

  Scene s;
  s.file = file.string();
  if (const YAML::Node cases = root["cases"]) {
    if (!cases.IsMap()) r.fail(cases, "cases is not a mapping", "case-name: {overrides}");
    for (const auto& kv : cases) s.case_names.push_back(kv.first.as<std::string>());
  }
  // Merged in place, not on a clone: a clone loses the source marks that errors point at.
  YAML::Node over;
  if (!case_name.empty()) {
    over = root["cases"] ? root["cases"][case_name] : YAML::Node();
    if (!over) {
      std::string names;
      for (const auto& n : s.case_names) names += (names.empty() ? "" : ", ") + n;
      throw InputError(file.string(), 0, 0, "no case named '" + case_name + "'", names.empty() ? "a scene with cases" : "one of: " + names);
    }
    s.case_name = case_name;
  }
  YAML::Node doc = root;
  doc.remove("cases");
  if (over && !over.IsNull()) {
    if (!over.IsMap()) r.fail(over, "case " + case_name + " is not a mapping", "overrides of the scene's keys");
    if (over["cases"] || over["velos_scene"]) r.fail(over, "a case may not override 'cases' or 'velos_scene'", "overrides of the scene's other keys");
    merge_into(doc, over);
  }
  for (const auto& o : overrides) apply_override(doc, o, r);

  r.expect_map(doc, {"velos_scene", "name", "description", "simulation", "geometry", "topology", "demographics", "minds",
                     "populations", "ship_motion", "tilted_walking", "imo_simplified", "cameras", "hazards"}, "the scene");
  s.name = r.text(r.child(doc, "name", true), "name");
  if (auto v = doc["description"]) s.description = r.text(v, "description");
  if (auto v = doc["simulation"]) read_simulation(r, v, s);
  read_geometry(r, r.child(doc, "geometry", true), s);
  if (auto v = doc["topology"]) read_topology(r, v, s);
  if (auto v = doc["demographics"]) s.demographics = r.existing_file(v, "demographics");
  read_minds(r, r.child(doc, "minds", true), s);
  read_populations(r, r.child(doc, "populations", true), s);
  for (const auto& p : s.populations)
    if (p.demographics && s.demographics.empty())
      throw InputError(s.file, p.where.line, p.where.column, "population " + p.name + " takes its speeds from the demographics, but the scene names no demographics file",
                       "demographics: FILE, or speed: {min, max} for the population");
  if (auto v = doc["tilted_walking"]) {
    // Before ship_motion, whose inclination.lambda, when given, replaces the file's push_lambda.
    s.tilted_walking = r.existing_file(v, "tilted_walking");
    auto& im = s.motion.effects.inclination_model;
    im.walking = std::make_shared<const crowd::TiltedWalking>(crowd::load_tilted_walking(s.tilted_walking));
    if (im.walking->window / s.dt > 200000.0)  // the ring of accelerations: 48 bytes a sample
      r.fail(v, "the tilted-walking window of " + std::to_string(im.walking->window) + " s holds more than 200,000 samples at dt " + std::to_string(s.dt) + " s",
             "a shorter dynamic window_s, or a larger simulation.dt");
    if (im.walking->push_lambda) im.lambda = *im.walking->push_lambda;
  }
  if (auto v = doc["hazards"]) read_hazards(r, v, s);  // before ship_motion: a flooding is a motion
  if (auto v = doc["ship_motion"]) read_motion(r, v, s);
  if (auto v = doc["imo_simplified"]) read_imo_simplified(r, v, s);
  if (auto v = doc["cameras"]) read_cameras(r, v, s);
  return s;
}

}  // namespace velos::scene
