#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include "common/nav/DistanceField.hpp"

using velos::Vec2;
using velos::nav::DistanceField;

namespace {

using Polygons = std::vector<std::vector<Vec2>>;

std::vector<Vec2> box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

constexpr double kCell = 0.1;
constexpr double kHalfCell = 0.5 * kCell;

// Points over and around the 10 x 4 rectangle, 0.13 m apart (off the grid's lattice).
std::vector<Vec2> probes() {
  std::vector<Vec2> out;
  for (double x = -0.5; x <= 10.5; x += 0.13)
    for (double y = -0.5; y <= 4.5; y += 0.13) out.emplace_back(x, y);
  return out;
}

}  // namespace

TEST(DistanceField, RectangleDistances) {
  const Polygons rect{box(0, 0, 10, 4)};
  const DistanceField field(rect);
  EXPECT_NEAR(field.distance({5, 1}), 1.0, kHalfCell);
  EXPECT_NEAR(field.distance({5, 2}), 2.0, kHalfCell);
  EXPECT_NEAR(field.distance({5, 3}), 1.0, kHalfCell);
  EXPECT_NEAR(field.distance({0.5, 2}), 0.5, kHalfCell);
  EXPECT_NEAR(field.distance({5, 0.02}), 0.02, kHalfCell);
  EXPECT_EQ(field.distance({5, -0.2}), 0.0);
  EXPECT_EQ(field.distance({-3, 2}), 0.0);
  EXPECT_EQ(field.distance({50, 50}), 0.0);  // beyond the grid
  // Everywhere: the distance to the nearest side within half a cell (interpolation across the
  // ridges is the only error here: the sides fall on cell boundaries).
  for (const Vec2& p : probes()) {
    const double exact = std::max(0.0, std::min({p.x(), 10.0 - p.x(), p.y(), 4.0 - p.y()}));
    EXPECT_NEAR(field.distance(p), exact, kHalfCell) << p.transpose();
  }
  EXPECT_TRUE(field.walkable({5, 2}));
  EXPECT_FALSE(field.walkable({5, -0.2}));
}

TEST(DistanceField, GradientPointsAwayFromTheNearestWall) {
  const DistanceField field(Polygons{box(0, 0, 10, 4)});
  const Vec2 g = field.gradient({5, 1});
  EXPECT_NEAR(g.x(), 0.0, 0.05);
  EXPECT_NEAR(g.y(), 1.0, 0.05);
  EXPECT_NEAR(field.gradient({5, 3}).y(), -1.0, 0.05);
  EXPECT_NEAR(field.gradient({0.7, 2}).x(), 1.0, 0.05);
  EXPECT_NEAR(field.gradient({9.3, 2}).x(), -1.0, 0.05);
  // Outside (in the grid's margin of two cells), it points back in.
  EXPECT_NEAR(field.gradient({5, -0.1}).y(), 1.0, 0.05);
}

TEST(DistanceField, SharedEdgesLeaveNoSeam) {
  const DistanceField whole(Polygons{box(0, 0, 10, 4)});
  // The same rectangle as a fan of triangles and two halves, with a shared diagonal edge.
  const Polygons pieces{{{0, 0}, {5, 0}, {5, 4}}, {{0, 0}, {5, 4}, {0, 4}}, box(5, 0, 10, 4)};
  const DistanceField split(pieces);
  for (const Vec2& p : probes())
    EXPECT_NEAR(split.distance(p), whole.distance(p), 1e-6) << p.transpose();
}

TEST(DistanceField, BlockingAndUnblocking) {
  DistanceField field(Polygons{box(0, 0, 10, 4)});
  std::vector<double> before;
  for (const Vec2& p : probes()) before.push_back(field.distance(p));

  const Vec2 lo(6.0, 1.5);
  const Vec2 hi(6.4, 2.5);
  field.set_blocked(lo, hi, true);
  const auto pts = probes();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2& p = pts[i];
    const double d = field.distance(p);
    EXPECT_LE(d, before[i] + 1e-6) << p.transpose();  // nothing rises
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) {
      EXPECT_EQ(d, 0.0) << p.transpose();
    }
    // Near the box: at most the distance to it, plus the half-cell error.
    const double to_box = (lo - p).cwiseMax(p - hi).cwiseMax(Vec2::Zero()).norm();
    EXPECT_LE(d, to_box + kHalfCell + 1e-9) << p.transpose();
  }
  EXPECT_EQ(field.distance({6.2, 2.0}), 0.0);
  EXPECT_LT(field.distance({6.5, 2.0}), 0.15);
  EXPECT_NEAR(field.distance({7.0, 2.0}), 0.6, kHalfCell);
  EXPECT_FALSE(field.walkable({6.2, 2.0}));
  EXPECT_NEAR(field.gradient({6.8, 2.0}).x(), 1.0, 0.05);

  field.set_blocked(lo, hi, false);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(field.distance(pts[i]), before[i]);
  // Unblocking never makes the deck's outside walkable.
  field.set_blocked({-1, -1}, {11, 5}, false);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(field.distance(pts[i]), before[i]);
}

// A polygon hazard zone blocks the cells it overlaps, not the corners of its bounds.
TEST(DistanceField, BlockingAPolygon) {
  DistanceField field(Polygons{box(0, 0, 10, 4)});
  const std::vector<Vec2> diamond{{5, 0.5}, {6.5, 2}, {5, 3.5}, {3.5, 2}};
  std::vector<double> before;
  for (const Vec2& p : probes()) before.push_back(field.distance(p));
  field.set_blocked(diamond, true);
  EXPECT_EQ(field.distance({5.0, 2.0}), 0.0);
  EXPECT_FALSE(field.walkable({5.0, 1.0}));
  EXPECT_FALSE(field.walkable({6.3, 2.0})) << "near a vertex";
  EXPECT_TRUE(field.walkable({6.2, 3.2})) << "a corner of its bounds, outside it";
  EXPECT_TRUE(field.walkable({3.7, 0.7}));
  EXPECT_NEAR(field.distance({6.2, 3.2}), (Vec2(6.2, 3.2) - Vec2(5.75, 2.75)).norm(), 2 * kCell) << "to the edge, not to the box";
  field.set_blocked(diamond, false);
  const auto pts = probes();
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(field.distance(pts[i]), before[i]);
  EXPECT_THROW(field.set_blocked(std::vector<Vec2>{{1, 1}, {2, 2}}, true), std::invalid_argument);
}

TEST(DistanceField, ThinBoxStillBlocks) {
  // A door narrower than a cell must still cut the passage.
  DistanceField field(Polygons{box(0, 0, 10, 1)});
  field.set_blocked({5.02, 0}, {5.03, 1}, true);
  EXPECT_EQ(field.distance({5.025, 0.5}), 0.0);
  EXPECT_FALSE(field.walkable({5.025, 0.5}));
}

TEST(DistanceField, BadInputThrows) {
  EXPECT_THROW(DistanceField(Polygons{}), std::invalid_argument);
  EXPECT_THROW(DistanceField(Polygons{box(0, 0, 1, 1)}, 0.0), std::invalid_argument);
  DistanceField field(Polygons{box(0, 0, 1, 1)});
  EXPECT_THROW(field.set_blocked({1, 1}, {0, 0}, true), std::invalid_argument);
}

// A 160 m x 26 m deck as 1 m squares (4,160 polygons sharing edges), at 0.1 m.
TEST(DistanceField, LargeDeckBuildAndLookupTimes) {
  Polygons squares;
  for (int x = 0; x < 160; ++x)
    for (int y = 0; y < 26; ++y) squares.push_back(box(x, y, x + 1, y + 1));
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  DistanceField field(squares, 0.1);
  const double build_s = std::chrono::duration<double>(clock::now() - t0).count();
  EXPECT_NEAR(field.distance({80, 13}), 13.0, kHalfCell);  // no seams between squares
  EXPECT_NEAR(field.distance({3, 13}), 3.0, kHalfCell);

  const auto t1 = clock::now();
  field.set_blocked({40, 0}, {40.2, 26}, true);
  const double block_s = std::chrono::duration<double>(clock::now() - t1).count();
  EXPECT_LT(field.distance({41, 13}), 0.85);

  constexpr int kLookups = 2'000'000;
  // Scattered points (a cache-unfriendly order, unlike a crowd sorted by position).
  const auto point = [](int i) {
    const auto u = static_cast<std::uint64_t>(i);
    return Vec2(0.5 + 159.0 * static_cast<double>((u * 7919) % 10007) / 10007.0,
                0.5 + 25.0 * static_cast<double>((u * 104729) % 9973) / 9973.0);
  };
  double sum = 0.0;
  const auto t2 = clock::now();
  for (int i = 0; i < kLookups; ++i) {
    sum += field.distance(point(i));
  }
  const double lookup_s = std::chrono::duration<double>(clock::now() - t2).count() / kLookups;
  const auto t3 = clock::now();
  Vec2 gsum = Vec2::Zero();
  for (int i = 0; i < kLookups; ++i) {
    gsum += field.gradient(point(i));
  }
  const double gradient_s = std::chrono::duration<double>(clock::now() - t3).count() / kLookups;
  EXPECT_GT(sum, 0.0);
  EXPECT_TRUE(gsum.allFinite());
  std::cout << "DistanceField 160 m x 26 m at 0.1 m (" << field.columns() << " x " << field.rows()
            << " cells): build " << build_s * 1e3 << " ms, set_blocked " << block_s * 1e3
            << " ms, distance() " << lookup_s * 1e9 << " ns, gradient() " << gradient_s * 1e9
            << " ns\n";
}
