#include "render/scene/DeckModel.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/nav/DeckMesh.hpp"
#include "render/scene/Palette.hpp"

namespace velos::render {

namespace {

using palette::Colour;

void add_triangle(std::vector<Vertex>& out, const Vec3& a, const Vec3& b, const Vec3& c, const Colour& colour) {
  Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  if (len < 1e-12) return;
  n /= len;
  for (const Vec3* p : {&a, &b, &c})
    out.push_back({{static_cast<float>(p->x()), static_cast<float>(p->y()), static_cast<float>(p->z())},
                   {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
                   {colour[0], colour[1], colour[2]}});
}

void add_quad(std::vector<Vertex>& out, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Colour& colour) {
  add_triangle(out, a, b, c, colour);
  add_triangle(out, a, c, d, colour);
}

/// Walls on the outline of a floor plan: the edges that only one floor triangle has, raised to
/// `height`. Vertices are matched to the millimetre, as meshes repeat them per face.
void extrude_outline(std::vector<Vertex>& out, const nav::TriangleMesh& mesh, double height) {
  using Key = std::array<long long, 3>;
  auto key = [](const Vec3& p) { return Key{std::llround(p.x() * 1000), std::llround(p.y() * 1000), std::llround(p.z() * 1000)}; };
  std::map<std::pair<Key, Key>, std::pair<int, std::pair<Vec3, Vec3>>> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = mesh.vertices[t[k]];
      const Vec3& b = mesh.vertices[t[(k + 1) % 3]];
      Key ka = key(a), kb = key(b);
      auto id = ka < kb ? std::make_pair(ka, kb) : std::make_pair(kb, ka);
      auto& e = edges[id];
      if (e.first++ == 0) e.second = {a, b};
    }
  const Vec3 up(0, 0, height);
  for (const auto& [id, e] : edges) {
    if (e.first != 1) continue;
    const auto& [a, b] = e.second;
    add_quad(out, a, b, b + up, a + up, palette::kWall);
  }
}

void add_stair(std::vector<Vertex>& out, const nav::Stair& s, double z_lower, double z_upper) {
  Vec2 along = s.upper - s.lower;
  if (along.norm() < 1e-6) return;
  along.normalize();
  const Vec2 side = Vec2(-along.y(), along.x()) * (s.width / 2);
  auto at = [](const Vec2& p, double z) { return Vec3(p.x(), p.y(), z + 0.01); };
  add_quad(out, at(s.lower - side, z_lower), at(s.upper - side, z_upper), at(s.upper + side, z_upper), at(s.lower + side, z_lower),
           palette::kStair);
}

/// Triangles of a simple polygon by ear clipping (either winding), as indices into `p`.
std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Vec2>& p) {
  std::vector<std::array<std::size_t, 3>> out;
  std::vector<std::size_t> left(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) left[i] = i;
  double area = 0;
  for (std::size_t i = 0; i < p.size(); ++i) area += p[i].x() * p[(i + 1) % p.size()].y() - p[(i + 1) % p.size()].x() * p[i].y();
  const double sign = area >= 0 ? 1.0 : -1.0;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  for (std::size_t guard = 0; left.size() > 3 && guard < p.size() * p.size(); ++guard) {
    bool clipped = false;
    for (std::size_t k = 0; k < left.size(); ++k) {
      const std::size_t a = left[(k + left.size() - 1) % left.size()], b = left[k], c = left[(k + 1) % left.size()];
      if (sign * cross(p[a], p[b], p[c]) <= 1e-12) continue;  // reflex or flat
      bool empty = true;
      for (std::size_t q : left) {
        if (q == a || q == b || q == c) continue;
        if (sign * cross(p[a], p[b], p[q]) >= 0 && sign * cross(p[b], p[c], p[q]) >= 0 && sign * cross(p[c], p[a], p[q]) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not a simple polygon: draw what was found
  }
  if (left.size() == 3) out.push_back({left[0], left[1], left[2]});
  return out;
}

/// Exits and assembly stations tinted on their deck's floor, so a picture shows where people go.
void add_areas(std::vector<Vertex>& out, const nav::Topology& topology, const std::map<std::uint16_t, double>& deck_z) {
  for (const auto& a : topology.areas) {
    if (a.kind != nav::AreaKind::Exit && a.kind != nav::AreaKind::AssemblyStation) continue;
    if (a.polygon.size() < 3 || !deck_z.count(a.deck)) continue;
    const double z = deck_z.at(a.deck) + 0.03;  // clear of the floor in a 24-bit depth buffer at 150 m
    const auto& colour = a.kind == nav::AreaKind::Exit ? palette::kExit : palette::kAssembly;
    for (const auto& t : triangulate(a.polygon)) {
      const Vec3 p0(a.polygon[t[0]].x(), a.polygon[t[0]].y(), z), p1(a.polygon[t[1]].x(), a.polygon[t[1]].y(), z),
          p2(a.polygon[t[2]].x(), a.polygon[t[2]].y(), z);
      add_triangle(out, p0, p1, p2, colour);
    }
  }
}

/// A box open at the top: the hull below the decks, down to under the waterline.
void add_hull(std::vector<Vertex>& out, const Eigen::AlignedBox3d& decks, double top) {
  const double x0 = decks.min().x() - 0.5, x1 = decks.max().x() + 0.5;
  const double y0 = decks.min().y() - 0.5, y1 = decks.max().y() + 0.5;
  const double z0 = -3.0, z1 = top;
  if (z1 <= z0) return;
  add_quad(out, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, palette::kHull);
  add_quad(out, {x1, y1, z0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, palette::kHull);
  add_quad(out, {x0, y1, z0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, palette::kHull);
  add_quad(out, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, palette::kHull);
  add_quad(out, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, palette::kHull);
}

}  // namespace

double DeckModel::floor_z(std::uint16_t deck, const Vec2& at) const {
  for (const auto& s : stairs) {
    if (deck != s.lower_deck && deck != s.upper_deck) continue;
    const Vec2 d = s.upper - s.lower;
    const double len2 = d.squaredNorm();
    if (len2 < 1e-12) continue;
    const double u = (at - s.lower).dot(d) / len2;
    if (u <= 0.0 || u >= 1.0) continue;
    const double lateral = std::abs((at - s.lower).x() * d.y() - (at - s.lower).y() * d.x()) / std::sqrt(len2);
    if (lateral > s.width / 2 + 0.1) continue;
    return deck_z.at(s.lower_deck) + u * (deck_z.at(s.upper_deck) - deck_z.at(s.lower_deck));
  }
  auto it = deck_z.find(deck);
  return it == deck_z.end() ? 0.0 : it->second;
}

DeckModel build_deck_model(const scene::Scene& scene) {
  DeckModel m;
  m.doors = scene.topology.doors;
  m.stairs = scene.topology.stairs;
  if (scene.body_radius > 0) m.body_radius = scene.body_radius;
  double lowest = 1e300;
  for (const auto& deck : scene.geometry.decks) {
    m.deck_z[deck.id] = deck.z;
    lowest = std::min(lowest, deck.z);
    const nav::TriangleMesh mesh = nav::load_mesh(deck.mesh, scene.geometry.scale, scene.geometry.up);
    bool has_walls = false;
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[t[0]];
      const Vec3& b = mesh.vertices[t[1]];
      const Vec3& c = mesh.vertices[t[2]];
      m.bounds.extend(a);
      m.bounds.extend(b);
      m.bounds.extend(c);
      const Vec3 n = (b - a).cross(c - a).normalized();
      const bool floor = std::abs(n.z()) > 0.7;
      has_walls |= !floor;
      add_triangle(m.ship_triangles, a, b, c, floor ? palette::kFloor : palette::kWall);
    }
    if (!has_walls) {
      extrude_outline(m.ship_triangles, mesh, scene.geometry.wall_height);
      m.extruded_decks.push_back(deck.id);
      m.bounds.extend(Vec3(m.bounds.max().x(), m.bounds.max().y(), deck.z + scene.geometry.wall_height));
    }
  }
  for (const auto& s : m.stairs) add_stair(m.ship_triangles, s, m.deck_z.at(s.lower_deck), m.deck_z.at(s.upper_deck));
  add_areas(m.ship_triangles, scene.topology, m.deck_z);
  add_hull(m.ship_triangles, m.bounds, lowest - 0.05);
  const double r = 20000.0;
  add_quad(m.sea_triangles, {-r, -r, 0}, {r, -r, 0}, {r, r, 0}, {-r, r, 0}, palette::kSea);
  return m;
}

}  // namespace velos::render
