#include "common/nav/Polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace velos::nav {

bool polygon_contains(std::span<const Vec2> outline, const Vec2& p) {
  bool inside = false;
  const std::size_t n = outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double polygon_area(std::span<const Vec2> outline) {
  double twice = 0.0;
  const std::size_t n = outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    twice += outline[j].x() * outline[i].y() - outline[i].x() * outline[j].y();
  return 0.5 * twice;
}

bool polygon_convex(std::span<const Vec2> outline) {
  const std::size_t n = outline.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = outline[(i + 1) % n] - outline[i];
    const Vec2 e2 = outline[(i + 2) % n] - outline[(i + 1) % n];
    if (e1.squaredNorm() == 0.0) return false;
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    if (cross == 0.0) return false;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  // Every turn one way can still wind twice round (a pentagram): the turns must add up to one.
  double turned = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = outline[(i + 1) % n] - outline[i];
    const Vec2 e2 = outline[(i + 2) % n] - outline[(i + 1) % n];
    turned += std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
  }
  return std::abs(std::abs(turned) - 2.0 * std::numbers::pi) < 1e-6;
}

std::vector<Vec2> simplified_outline(std::span<const Vec2> outline) {
  std::vector<Vec2> v(outline.begin(), outline.end());
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < v.size() && v.size() >= 3; ++i) {
      const Vec2& prev = v[(i + v.size() - 1) % v.size()];
      const Vec2& next = v[(i + 1) % v.size()];
      const Vec2 a = v[i] - prev, b = next - v[i];
      const double scale = a.norm() * b.norm();
      const bool repeated = a.norm() <= 1e-12 * std::max(1.0, v[i].norm());
      const bool in_line = !repeated && std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-9 * scale && a.dot(b) > 0.0;
      if (repeated || in_line) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  return v;
}

bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& min, const Vec2& max) {
  double t0 = 0.0, t1 = 1.0;  // Liang-Barsky: clip the segment to each slab
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] < min[k] || a[k] > max[k]) return false;
      continue;
    }
    double ta = (min[k] - a[k]) / d[k], tb = (max[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); }

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on segment p-q, given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on(c, d, a)) || (d2 == 0 && on(c, d, b)) || (d3 == 0 && on(a, b, c)) || (d4 == 0 && on(a, b, d));
}

}  // namespace

bool segment_meets_polygon(std::span<const Vec2> outline, const Vec2& a, const Vec2& b) {
  if (polygon_contains(outline, a) || polygon_contains(outline, b)) return true;
  const std::size_t n = outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    if (segments_cross(a, b, outline[j], outline[i])) return true;
  return false;
}

bool polygon_meets_box(std::span<const Vec2> outline, const Vec2& min, const Vec2& max) {
  for (const Vec2& v : outline)
    if ((v.array() >= min.array()).all() && (v.array() <= max.array()).all()) return true;
  const Vec2 corners[] = {min, Vec2(max.x(), min.y()), max, Vec2(min.x(), max.y())};
  for (const Vec2& c : corners)
    if (polygon_contains(outline, c)) return true;
  const std::size_t n = outline.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    if (segment_meets_box(outline[j], outline[i], min, max)) return true;
  return false;
}

}  // namespace velos::nav
