#pragma once
#include <span>
#include <vector>

#include "common/math/Vec.hpp"

namespace velos::nav {

/// True if `p` is inside the simple polygon `outline` (even-odd rule; points on an edge may go
/// either way).
bool polygon_contains(std::span<const Vec2> outline, const Vec2& p);

/// Signed area, m^2: positive when counter-clockwise.
double polygon_area(std::span<const Vec2> outline);

/// True if `outline` (3 or more vertices, either turn) is strictly convex: every turn the same way,
/// no two vertices the same.
bool polygon_convex(std::span<const Vec2> outline);

/// `outline` without repeated vertices (the first given again at the end, say) and without
/// vertices in line with their neighbours (to 1e-9 of the edges' lengths): how an author's polygon
/// is checked for convexity and baked.
std::vector<Vec2> simplified_outline(std::span<const Vec2> outline);

/// True if segment a-b meets the box [min, max] (its edges included).
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& min, const Vec2& max);

/// True if segment a-b meets the simple polygon `outline`: an end inside it, or an edge crossed.
bool segment_meets_polygon(std::span<const Vec2> outline, const Vec2& a, const Vec2& b);

/// True if the box [min, max] and the simple polygon `outline` overlap.
bool polygon_meets_box(std::span<const Vec2> outline, const Vec2& min, const Vec2& max);

}  // namespace velos::nav
