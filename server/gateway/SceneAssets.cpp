#include "server/gateway/SceneAssets.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "common/scene/ScenarioRun.hpp"
#include "common/scene/SceneLoader.hpp"
#include "common/scene/World.hpp"
#include "render/scene/DeckModel.hpp"
#include "render/scene/Palette.hpp"
#include "render/timeline/SourceFiles.hpp"
#include "server/gateway/Glb.hpp"

namespace velos::gateway {

namespace {

using nlohmann::json;

const char* area_kind(nav::AreaKind k) {
  switch (k) {
    case nav::AreaKind::Room: return "room";
    case nav::AreaKind::Exit: return "exit";
    case nav::AreaKind::AssemblyStation: return "assembly";
    case nav::AreaKind::Measurement: return "measurement";
  }
  return "room";
}

json colour(const render::palette::Colour& c) { return {c[0], c[1], c[2]}; }
json point(const Vec2& p) { return {p.x(), p.y()}; }

json palette_json() {
  namespace p = render::palette;
  json groups = json::array();
  for (const auto& g : p::kGroups) groups.push_back(colour(g));
  return {{"sky", colour(p::kSky)},          {"sea", colour(p::kSea)},           {"hull", colour(p::kHull)},
          {"floor", colour(p::kFloor)},      {"wall", colour(p::kWall)},         {"stair", colour(p::kStair)},
          {"door_closed", colour(p::kDoorClosed)}, {"door_open", colour(p::kDoorOpen)}, {"blocked", colour(p::kBlocked)},
          {"assembly", colour(p::kAssembly)}, {"exit", colour(p::kExit)},        {"waiting", colour(p::kWaiting)},
          {"interrupted", colour(p::kInterrupted)}, {"arrived", colour(p::kArrived)}, {"avatar", colour(p::kAvatar)},
          {"groups", groups}};
}

/// 1 cm while every point of the decks is within 327 m of their middle; coarser for larger ships.
Quantiser quantiser_for(const Eigen::AlignedBox3d& b) {
  Quantiser q;
  if (b.isEmpty()) return q;
  const Eigen::Vector3d c = b.center();
  q.origin_x = static_cast<float>(c.x());
  q.origin_y = static_cast<float>(c.y());
  const double half = 0.5 * std::max(b.sizes().x(), b.sizes().y()) + 1.0;
  q.quantum = static_cast<float>(std::max(0.01, std::ceil(half / 32000.0 * 100.0) / 100.0));
  return q;
}

}  // namespace

SceneAssets make_scene_assets(const std::filesystem::path& scene_file, const std::string& case_name) {
  SceneAssets out;
  out.scene = scene::load_scene(scene_file, case_name);
  const scene::Scene& sc = out.scene;
  const render::DeckModel model = render::build_deck_model(sc);
  out.decks_glb = write_glb(model.ship_triangles);
  out.quantiser = quantiser_for(model.bounds);

  json decks = json::array();
  for (std::size_t i = 0; i < sc.geometry.decks.size(); ++i) {
    const auto& d = sc.geometry.decks[i];
    out.deck_index[d.id] = static_cast<std::uint8_t>(std::min<std::size_t>(i, 254));
    decks.push_back({{"id", d.id}, {"name", d.name}, {"z", model.deck_z.count(d.id) ? model.deck_z.at(d.id) : d.z}});
  }
  json doors = json::array();
  for (const auto& d : sc.topology.doors) {
    json outline = json::array();
    for (const auto& v : d.outline) outline.push_back(point(v));
    doors.push_back({{"name", d.name}, {"deck", d.deck}, {"min", point(d.min)}, {"max", point(d.max)}, {"open", d.open}, {"outline", outline}});
  }
  json hazard_zones = json::array();
  for (const auto& z : sc.hazards.zones) {
    json outline = json::array();
    for (const auto& v : z.outline) outline.push_back(point(v));
    hazard_zones.push_back({{"name", z.name}, {"deck", z.deck}, {"min", point(z.min)}, {"max", point(z.max)}, {"outline", outline}});
  }
  json areas = json::array();
  for (const auto& a : sc.topology.areas) {
    json polygon = json::array();
    for (const auto& v : a.polygon) polygon.push_back(point(v));
    areas.push_back({{"name", a.name}, {"kind", area_kind(a.kind)}, {"deck", a.deck}, {"polygon", polygon}});
  }
  json points = json::array();
  for (const auto& [name, p] : sc.points) points.push_back({{"name", name}, {"deck", p.deck}, {"at", point(p.at)}});
  json stairs = json::array();
  for (const auto& s : sc.topology.stairs)
    stairs.push_back({{"name", s.name}, {"lower_deck", s.lower_deck}, {"upper_deck", s.upper_deck}, {"lower", point(s.lower)},
                      {"upper", point(s.upper)}, {"width", s.width}});
  json groups = json::array();
  for (const auto& p : sc.populations) groups.push_back(p.name);
  const auto& b = model.bounds;
  const Eigen::Vector3d lo = b.isEmpty() ? Eigen::Vector3d::Zero() : b.min();
  const Eigen::Vector3d hi = b.isEmpty() ? Eigen::Vector3d::Zero() : b.max();
  out.scene_json = json{{"name", sc.name},
                        {"case", sc.case_name},
                        {"decks", decks},
                        {"bounds", {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}}},
                        {"doors", doors},
                        {"hazard_zones", hazard_zones},
                        {"areas", areas},
                        {"points", points},
                        {"stairs", stairs},
                        {"groups", groups},
                        {"body", {{"radius", model.body_radius}, {"height", model.body_height}}},
                        {"palette", palette_json()},
                        {"quantum", out.quantiser.quantum},
                        {"origin", {out.quantiser.origin_x, out.quantiser.origin_y}}}
                       .dump();
  return out;
}

std::vector<std::uint16_t> agent_groups(const scene::Scene& sc, std::uint64_t seed) {
  try {
    const scene::World world = scene::build_world(sc, nullptr, true);
    return render::group_indices(sc, scene::make_run(sc, world, seed).group_names);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "velos-gateway: warning: the populations of %s could not be made (%s): one colour for all\n",
                 sc.name.c_str(), e.what());
    return {};
  }
}

}  // namespace velos::gateway
