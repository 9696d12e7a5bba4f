#include "common/nav/DistanceField.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "common/nav/Polygon.hpp"

namespace velos::nav {

namespace {

constexpr int kMargin = 2;     // cells of non-walkable border around the polygons' bounds
constexpr double kFar = 1e20;  // "no feature" in the squared transform; finite to avoid inf - inf

// Felzenszwalb & Huttenlocher (2012), one dimension: d[q] = min_p (q - p)^2 + f[p], in O(n) by
// the lower envelope of parabolas rooted at each p. v and z are scratch of size n and n + 1.
void edt_1d(const double* f, double* d, int n, int* v, double* z) {
  const auto intersect = [&](int q, int p) {
    return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
           (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kFar;
  z[1] = kFar;
  for (int q = 1; q < n; ++q) {
    // |s| < kFar / 2 for values in [0, kFar], so the loop stops at k = 0 at the latest.
    double s = intersect(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kFar;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

// Squared distance (cells^2) from each cell centre to the nearest cell centre where `feature`
// holds, on an nx x ny row-major grid: columns, then rows.
std::vector<double> squared_edt(const std::vector<std::uint8_t>& feature, int nx, int ny) {
  const std::size_t w = static_cast<std::size_t>(nx);
  std::vector<double> grid(feature.size());
  for (std::size_t i = 0; i < feature.size(); ++i) grid[i] = feature[i] ? 0.0 : kFar;
  const int n = std::max(nx, ny);
  std::vector<double> f(static_cast<std::size_t>(n));
  std::vector<double> d(static_cast<std::size_t>(n));
  std::vector<int> v(static_cast<std::size_t>(n));
  std::vector<double> z(static_cast<std::size_t>(n) + 1);
  for (std::size_t x = 0; x < w; ++x) {
    for (int y = 0; y < ny; ++y)
      f[static_cast<std::size_t>(y)] = grid[static_cast<std::size_t>(y) * w + x];
    edt_1d(f.data(), d.data(), ny, v.data(), z.data());
    for (int y = 0; y < ny; ++y)
      grid[static_cast<std::size_t>(y) * w + x] = d[static_cast<std::size_t>(y)];
  }
  for (int y = 0; y < ny; ++y) {
    double* row = grid.data() + static_cast<std::size_t>(y) * w;
    std::copy(row, row + w, f.begin());
    edt_1d(f.data(), row, nx, v.data(), z.data());
  }
  return grid;
}

}  // namespace

DistanceField::DistanceField(std::span<const std::vector<Vec2>> walkable, double resolution)
    : resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("DistanceField: resolution must be positive");
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const auto& polygon : walkable)
    for (const Vec2& p : polygon) {
      if (!p.allFinite()) throw std::invalid_argument("DistanceField: non-finite vertex");
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  if (!(lo.array() <= hi.array()).all())
    throw std::invalid_argument("DistanceField: no walkable polygon");
  origin_ = lo - Vec2::Constant(kMargin * resolution);
  const auto cells = [&](double extent) {
    const double n = std::ceil(extent / resolution) + 2 * kMargin;
    if (n > 1e5) throw std::invalid_argument("DistanceField: grid too large for this resolution");
    return static_cast<int>(n);
  };
  nx_ = cells(hi.x() - lo.x());
  ny_ = cells(hi.y() - lo.y());
  const std::size_t total = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  inside_.assign(total, 0);
  blocked_.assign(total, 0);

  // Scanline fill at cell-centre rows. A cell is in when its centre x is in [x_enter, x_leave),
  // and shared edges give bit-identical crossings (endpoints are ordered first), so polygons
  // sharing an edge leave neither a gap nor a double cell there.
  std::vector<double> xs;
  for (const auto& polygon : walkable) {
    const std::size_t n = polygon.size();
    if (n < 3) continue;
    double pymin = polygon[0].y();
    double pymax = pymin;
    for (const Vec2& p : polygon) {
      pymin = std::min(pymin, p.y());
      pymax = std::max(pymax, p.y());
    }
    const int iy0 = std::max(0, static_cast<int>(std::floor((pymin - origin_.y()) / resolution_)));
    const int iy1 =
        std::min(ny_ - 1, static_cast<int>(std::ceil((pymax - origin_.y()) / resolution_)));
    for (int iy = iy0; iy <= iy1; ++iy) {
      const double yc = origin_.y() + (iy + 0.5) * resolution_;
      xs.clear();
      for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        Vec2 a = polygon[j];
        Vec2 b = polygon[i];
        if ((a.y() > yc) == (b.y() > yc)) continue;
        if (a.y() > b.y() || (a.y() == b.y() && a.x() > b.x())) std::swap(a, b);
        xs.push_back(a.x() + (yc - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        const auto first_centre = [&](double x) {
          return static_cast<int>(std::ceil((x - origin_.x()) / resolution_ - 0.5));
        };
        const int ix0 = std::max(0, first_centre(xs[k]));
        const int ix1 = std::min(nx_, first_centre(xs[k + 1]));
        for (int ix = ix0; ix < ix1; ++ix) inside_[index(ix, iy)] = 1;
      }
    }
  }
  recompute();
}

void DistanceField::recompute() {
  // Values live on the cells' corners (nodes), which makes them exact distances to the
  // staircase boundary of the walkable cells: the nearest point of a boundary made of cell edges
  // seen from a lattice node is itself a node, one that touches both kinds of cell.
  const int mx = nx_ + 1;
  const int my = ny_ + 1;
  const std::size_t nodes = static_cast<std::size_t>(mx) * static_cast<std::size_t>(my);
  std::vector<std::uint8_t> near_open(nodes, 0);  // touches a walkable cell
  std::vector<std::uint8_t> near_wall(nodes, 0);  // touches a non-walkable cell or the border
  for (int y = 0; y < my; ++y)
    for (int x = 0; x < mx; ++x) {
      const std::size_t n =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(mx) + static_cast<std::size_t>(x);
      for (int cy = y - 1; cy <= y; ++cy)
        for (int cx = x - 1; cx <= x; ++cx) {
          const bool open = cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_ && inside_[index(cx, cy)] &&
                            !blocked_[index(cx, cy)];
          (open ? near_open : near_wall)[n] = 1;
        }
    }
  const std::vector<double> to_wall = squared_edt(near_wall, mx, my);
  const std::vector<double> to_open = squared_edt(near_open, mx, my);
  signed_.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i)
    signed_[i] = static_cast<float>((std::sqrt(to_wall[i]) - std::sqrt(to_open[i])) * resolution_);
}

double DistanceField::sample(const Vec2& p) const {
  const int mx = nx_ + 1;
  const double gx = std::clamp((p.x() - origin_.x()) / resolution_, 0.0, static_cast<double>(nx_));
  const double gy = std::clamp((p.y() - origin_.y()) / resolution_, 0.0, static_cast<double>(ny_));
  const int ix = std::min(static_cast<int>(gx), nx_ - 1);
  const int iy = std::min(static_cast<int>(gy), ny_ - 1);
  const double tx = gx - ix;
  const double ty = gy - iy;
  const float* row0 = signed_.data() + static_cast<std::size_t>(iy) * static_cast<std::size_t>(mx) +
                      static_cast<std::size_t>(ix);
  const float* row1 = row0 + mx;
  const double bottom = row0[0] + (row0[1] - row0[0]) * tx;
  const double top = row1[0] + (row1[1] - row1[0]) * tx;
  return bottom + (top - bottom) * ty;
}

double DistanceField::distance(const Vec2& p) const { return std::max(0.0, sample(p)); }

Vec2 DistanceField::gradient(const Vec2& p) const {
  const double h = resolution_;
  const double scale = 0.5 / h;
  return {(sample({p.x() + h, p.y()}) - sample({p.x() - h, p.y()})) * scale,
          (sample({p.x(), p.y() + h}) - sample({p.x(), p.y() - h})) * scale};
}

bool DistanceField::walkable(const Vec2& p) const {
  const double fx = std::floor((p.x() - origin_.x()) / resolution_);
  const double fy = std::floor((p.y() - origin_.y()) / resolution_);
  if (fx < 0 || fy < 0 || fx >= nx_ || fy >= ny_) return false;
  const std::size_t i = index(static_cast<int>(fx), static_cast<int>(fy));
  return inside_[i] && !blocked_[i];
}

void DistanceField::set_blocked(const Vec2& min, const Vec2& max, bool blocked) {
  if (!min.allFinite() || !max.allFinite() || !(min.array() <= max.array()).all())
    throw std::invalid_argument("DistanceField::set_blocked: min must be <= max and finite");
  mark(min, max, {}, blocked);
}

void DistanceField::set_blocked(std::span<const Vec2> outline, bool blocked) {
  if (outline.size() < 3) throw std::invalid_argument("DistanceField::set_blocked: an outline of fewer than 3 vertices");
  Vec2 min = outline[0], max = outline[0];
  for (const Vec2& p : outline) {
    if (!p.allFinite()) throw std::invalid_argument("DistanceField::set_blocked: an outline vertex that is not finite");
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  mark(min, max, outline, blocked);
}

void DistanceField::mark(const Vec2& min, const Vec2& max, std::span<const Vec2> outline, bool blocked) {
  // Cells whose square overlaps the box (and the outline, if given); a degenerate box still takes
  // the cell it lies in.
  const auto range = [&](double lo, double hi, double o, int n) {
    const double first = std::floor((lo - o) / resolution_);
    const double last = std::max(first, std::ceil((hi - o) / resolution_) - 1.0);
    return std::pair<int, int>{static_cast<int>(std::clamp(first, -1.0, static_cast<double>(n))),
                               static_cast<int>(std::clamp(last, -1.0, static_cast<double>(n)))};
  };
  const auto [x0, x1] = range(min.x(), max.x(), origin_.x(), nx_);
  const auto [y0, y1] = range(min.y(), max.y(), origin_.y(), ny_);
  bool changed = false;
  for (int iy = std::max(y0, 0); iy <= std::min(y1, ny_ - 1); ++iy)
    for (int ix = std::max(x0, 0); ix <= std::min(x1, nx_ - 1); ++ix) {
      if (!outline.empty() &&
          !polygon_meets_box(outline, origin_ + Vec2(ix, iy) * resolution_, origin_ + Vec2(ix + 1, iy + 1) * resolution_))
        continue;
      std::uint8_t& b = blocked_[index(ix, iy)];
      changed = changed || b != static_cast<std::uint8_t>(blocked);
      b = blocked ? 1 : 0;
    }
  if (changed) recompute();
}

}  // namespace velos::nav
