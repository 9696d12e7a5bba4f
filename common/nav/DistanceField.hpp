#pragma once
/// Clearance from walls on one deck, sampled on a regular grid for O(1) lookups.
#include <cstdint>
#include <span>
#include <vector>

#include "common/math/Vec.hpp"

namespace velos::nav {

/// Euclidean distance (m) from points of the deck plane (ship x, y) to the nearest non-walkable
/// point, on a grid of square cells. A cell is walkable when its centre lies in one of the
/// walkable polygons and it is not blocked, so the walkable area is the polygons' union to
/// within half a cell. The field is stored signed at the cells' corners (positive inside, minus
/// the distance to the walkable area outside), exact there for that area of cells, and
/// interpolated bilinearly in between. Error: below half a cell (largest along ridges, the points
/// equidistant from two walls, and near sloped walls).
///
/// Fed NavMesh::walkable_polygons(), distances are to the edge of the navmesh, which already
/// keeps agent_radius from walls; add that radius back for the clearance to the wall itself.
class DistanceField {
 public:
  /// @param walkable   simple polygons (m, ship x, y; either winding); their union is walkable.
  ///                   Polygons may share edges. Must hold at least one vertex.
  /// @param resolution cell size, m. Must be positive. Build and memory cost grow as
  ///                   1/resolution^2 (a 160 m x 26 m deck at 0.1 m: 0.42 M cells, 2.5 MB).
  /// @throws std::invalid_argument on a non-positive resolution or no vertices.
  explicit DistanceField(std::span<const std::vector<Vec2>> walkable, double resolution = 0.1);

  /// Distance (m) from `p` to the nearest non-walkable point; 0 outside the walkable area (in
  /// any non-walkable cell) and beyond the grid. O(1): one bilinear lookup of 4 floats.
  double distance(const Vec2& p) const;

  /// Direction of increasing distance (away from the nearest wall) at `p`, by central differences
  /// one cell apart of the signed field. Length about 1 away from ridges (points equidistant from
  /// two walls), where it shrinks towards 0; outside the walkable area it points back into it.
  /// O(1): four bilinear lookups.
  Vec2 gradient(const Vec2& p) const;

  /// Marks every cell overlapping the box [min, max] (m) blocked (a closed door, an obstacle) or
  /// not, then recomputes the field if anything changed. Unblocking restores the cells'
  /// walkability from the polygons, so it also clears overlapping boxes blocked separately.
  /// Cost: two exact Euclidean distance transforms (Felzenszwalb-Huttenlocher, separable
  /// passes, one for each sign) over the whole grid, O(cells): about 11-26 ms for a 160 m x 26 m
  /// deck at 0.1 m (0.42 M cells). @throws std::invalid_argument unless min <= max, finite.
  void set_blocked(const Vec2& min, const Vec2& max, bool blocked);
  /// The same for every cell overlapping the simple polygon `outline` (a polygon hazard zone).
  void set_blocked(std::span<const Vec2> outline, bool blocked);

  /// True if the cell containing `p` is walkable (and not blocked).
  bool walkable(const Vec2& p) const;

  double resolution() const { return resolution_; }
  /// Lower-left corner of the grid, m.
  const Vec2& origin() const { return origin_; }
  int columns() const { return nx_; }
  int rows() const { return ny_; }

 private:
  void recompute();
  /// set_blocked's work: the cells overlapping [min, max] and, unless it is empty, `outline`.
  void mark(const Vec2& min, const Vec2& max, std::span<const Vec2> outline, bool blocked);
  double sample(const Vec2& p) const;  // bilinear signed distance, m
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix);
  }

  double resolution_;
  Vec2 origin_;
  int nx_{0};
  int ny_{0};
  std::vector<std::uint8_t> inside_;   // cell centre in a polygon
  std::vector<std::uint8_t> blocked_;  // set_blocked
  std::vector<float> signed_;          // m, at the (nx+1) x (ny+1) cell corners, x fastest
};

}  // namespace velos::nav
