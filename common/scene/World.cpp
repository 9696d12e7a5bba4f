#include "common/scene/World.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/nav/Polygon.hpp"
#include "common/scene/SceneError.hpp"
#include "common/ship/AccelerometerRecord.hpp"
#include "common/ship/MotionHistory.hpp"
#include "common/ship/RaoTable.hpp"
#include "common/ship/ShiftedMotion.hpp"
#include "common/ship/SynthesizedMotion.hpp"

namespace velos::scene {

namespace fs = std::filesystem;

namespace {

nav::NavMesh cached_navmesh(const DeckSpec& d, const nav::TriangleMesh& mesh, const Scene& s) {
  std::vector<nav::DoorZone> zones;
  for (const auto& door : s.topology.doors)
    if (door.deck == d.id) zones.push_back({door.name, door.min, door.max, door.outline});
  const std::uint64_t key = nav::NavMesh::cache_key(mesh, s.geometry.navmesh, zones);
  // The key is in the name, so scenes that share a mesh with different doors keep a cache each.
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(key));
  const fs::path cache = fs::path(d.mesh.string() + "." + hex + ".navmesh");
  if (auto hit = nav::NavMesh::load(cache, key)) return std::move(*hit);
  nav::NavMesh built = nav::NavMesh::build(mesh, s.geometry.navmesh, zones);
  try {
    built.save(cache);
  } catch (const std::exception&) {
    // The cache is an optimisation: a read-only scene folder just rebuilds every time.
  }
  return built;
}

}  // namespace

std::unique_ptr<nav::DeckNavigation> build_navigation(const Scene& s) {
  std::vector<nav::DeckGeometry> decks;
  for (const auto& d : s.geometry.decks) {
    const nav::TriangleMesh mesh = nav::load_mesh(d.mesh, s.geometry.scale, s.geometry.up);
    nav::DeckGeometry g = nav::assemble_deck(d.id, d.z, cached_navmesh(d, mesh, s), s.topology.doors, s.geometry.wall_field_resolution);
    decks.push_back(std::move(g));
  }
  return std::make_unique<nav::DeckNavigation>(std::move(decks), s.topology);
}

void build_motion(const Scene& s, World& w) {
  const MotionSpec& m = s.motion;
  switch (m.source) {
    case MotionSourceKind::None: return;
    case MotionSourceKind::Rao: {
      const ship::RaoTable rao = m.file.extension() == ".4" ? ship::read_wamit4(m.file, m.ulen) : ship::read_rao_csv(m.file);
      double w0 = 0, w1 = 0;
      ship::default_frequency_range(m.spectrum, w0, w1);
      const ship::SynthesizedMotion synth(ship::discretize(m.spectrum, m.components, w0, w1, m.sea_seed), rao, m.heading_deg);
      w.variance_outside_rao = synth.variance_outside_rao();
      // Sampled once at the scene's dt: every run then reads the record instead of summing
      // hundreds of components at every tick. Between samples the analytic values are
      // interpolated linearly (error (w dt)^2 / 8 relative at the highest wave frequency).
      std::vector<ship::ShipState> samples;
      const auto n = static_cast<std::size_t>(std::ceil(m.record_duration / s.dt)) + 1;
      samples.reserve(n);
      for (std::size_t i = 0; i < n; ++i) samples.push_back(synth.at(static_cast<double>(i) * s.dt));
      w.motion = std::make_shared<ship::InterpolatedMotion>(std::move(samples));
      w.latest_start = std::max(0.0, m.record_duration - s.duration);
      break;
    }
    case MotionSourceKind::History: {
      auto rec = std::make_shared<ship::InterpolatedMotion>(ship::motion_from_history(ship::read_motion_history(m.file), m.smoothing));
      if (rec->t_end() - rec->t_begin() < s.duration)
        throw InputError(m.file.string(), 0, 0, "the motion history lasts " + std::to_string(rec->t_end() - rec->t_begin()) + " s, less than the scene's duration", "a record at least simulation.duration long");
      w.latest_start = rec->t_end() - rec->t_begin() - s.duration;
      w.motion = std::make_shared<ship::ShiftedMotion>(rec, rec->t_begin());
      break;
    }
    case MotionSourceKind::Accelerometer: {
      auto rec = std::make_shared<ship::InterpolatedMotion>(ship::read_accelerometer(m.file).motion);
      if (rec->t_end() - rec->t_begin() < s.duration)
        throw InputError(m.file.string(), 0, 0, "the accelerometer record is shorter than the scene's duration", "a record at least simulation.duration long");
      w.latest_start = rec->t_end() - rec->t_begin() - s.duration;
      // The record is the motion of the sensor: carry it to P.
      w.motion = std::make_shared<ship::ShiftedMotion>(rec, rec->t_begin(), -m.sensor);
      break;
    }
  }
  if (!m.random_start) w.latest_start = 0.0;
}

namespace {

/// Reachability with every door open; the doors are put back as they were.
bool reachable_with_doors_open(nav::DeckNavigation& nav, const nav::Topology& t, std::uint16_t from_deck, const Vec2& from,
                               std::uint16_t to_deck, const Vec2& to) {
  if (nav.plan_leg(from_deck, from, to_deck, to)) return true;
  std::vector<std::string> opened;
  for (const auto& d : t.doors)
    if (nav.set_door_open(d.name, true)) opened.push_back(d.name);
  const bool ok = nav.plan_leg(from_deck, from, to_deck, to).has_value();
  for (const auto& name : opened) nav.set_door_open(name, false);
  return ok;
}

const nav::Area* find_area(const Scene& s, const std::string& name) {
  for (const auto& a : s.topology.areas)
    if (a.name == name) return &a;
  return nullptr;
}

}  // namespace

World build_world(const Scene& s, const World* share, bool doors_may_open) {
  World w;
  w.navigation = build_navigation(s);
  if (share) {
    w.demographics = share->demographics;
    w.motion = share->motion;
    w.latest_start = share->latest_start;
    w.variance_outside_rao = share->variance_outside_rao;
    return w;
  }
  if (!s.demographics.empty()) w.demographics = crowd::load_demographics(s.demographics);
  build_motion(s, w);

  for (const auto& [name, p] : s.points)
    if (!w.navigation->walkable(p.deck, p.at, 0.5))
      throw InputError(s.file, p.where.line, p.where.column, "point " + name + " is not on the walkable area of deck " + std::to_string(p.deck),
                       "a point on the deck's floor, at least the agent radius from walls");
  for (const auto& pop : s.populations) {
    if (pop.response.kind == ResponseSpec::Kind::Distribution && (!w.demographics || !w.demographics->find_response(pop.response.distribution)))
      throw InputError(s.file, pop.where.line, pop.where.column, "population " + pop.name + ": no response-time distribution '" + pop.response.distribution + "' in the demographics",
                       "the id of a response time of the demographics file");
    auto place = [&](const std::string& n) {
      if (auto it = s.points.find(n); it != s.points.end()) return std::pair{it->second.deck, it->second.at};
      const nav::Area* a = find_area(s, n);
      Vec2 c = Vec2::Zero();
      for (const auto& v : a->polygon) c += v;
      return std::pair{a->deck, Vec2(c / static_cast<double>(a->polygon.size()))};
    };
    const auto [from_deck, from] = place(pop.start);
    const auto [to_deck, to] = place(pop.target);
    if (!w.navigation->walkable(to_deck, to, 0.5))
      throw InputError(s.file, pop.target_where.line, pop.target_where.column, "the target " + pop.target + " of population " + pop.name + " is not on a walkable area",
                       "a target on the deck's floor");
    if (doors_may_open ? !reachable_with_doors_open(*w.navigation, s.topology, from_deck, from, to_deck, to)
                       : !w.navigation->plan_leg(from_deck, from, to_deck, to))
      throw InputError(s.file, pop.target_where.line, pop.target_where.column, "the target " + pop.target + " of population " + pop.name + " cannot be reached from " + pop.start,
                       doors_may_open ? "a target connected to the start by doors (open or closed) and stairs"
                                      : "a target connected to the start by open doors and stairs (velos-server lets closed doors be opened)");
  }
  return w;
}

}  // namespace velos::scene
