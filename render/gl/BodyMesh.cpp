#include "render/gl/BodyMesh.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace velos::render {

namespace {

/// A closed solid of revolution about z from a profile of (z, r, normal's z share) points, bottom
/// to top; the first and last points sit on the axis.
void revolve(IndexedMesh& m, const std::vector<std::pair<Vec2, Vec2>>& profile, int seg) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (const auto& [zr, n] : profile)
    for (int k = 0; k < seg; ++k) {
      const double a = 2 * M_PI * k / seg, c = std::cos(a), s = std::sin(a);
      m.vertices.push_back({{float(zr.y() * c), float(zr.y() * s), float(zr.x())},
                            {float(n.y() * c), float(n.y() * s), float(n.x())},
                            {1, 1, 1}});
    }
  const auto ring = [&](std::size_t i, int k) { return base + static_cast<std::uint32_t>(i * seg + (k % seg)); };
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    for (int k = 0; k < seg; ++k) {
      const std::uint32_t a = ring(i, k), b = ring(i, k + 1), c = ring(i + 1, k + 1), d = ring(i + 1, k);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
}

/// Profile of a sphere cap from angle a0 to a1 (radians from the equator) about centre z.
void cap(std::vector<std::pair<Vec2, Vec2>>& p, double z, double r, double a0, double a1, int rings) {
  for (int i = 0; i <= rings; ++i) {
    const double a = a0 + (a1 - a0) * i / rings;
    p.push_back({Vec2(z + r * std::sin(a), std::max(r * std::cos(a), 1e-3)), Vec2(std::sin(a), std::cos(a))});
  }
}

}  // namespace

IndexedMesh body_mesh(double radius, double height, int segments, int cap_rings) {
  segments = std::max(segments, 3);
  cap_rings = std::max(cap_rings, 1);
  IndexedMesh m;
  const double shoulders = height - 0.30;
  std::vector<std::pair<Vec2, Vec2>> trunk;
  cap(trunk, radius, radius, -M_PI / 2, 0.0, cap_rings);
  cap(trunk, shoulders - radius, radius, 0.0, M_PI / 2, cap_rings);
  revolve(m, trunk, segments);
  const double head_r = 0.12;
  std::vector<std::pair<Vec2, Vec2>> head;
  cap(head, height - head_r, head_r, -M_PI / 2, M_PI / 2, std::max(2, cap_rings + 1));
  revolve(m, head, segments);
  return m;
}

}  // namespace velos::render
