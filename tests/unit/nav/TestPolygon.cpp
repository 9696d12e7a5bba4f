// The plane geometry of polygon hazard zones (common/nav/Polygon.cpp).
#include <gtest/gtest.h>

#include <vector>

#include "common/nav/Polygon.hpp"

using velos::Vec2;
using namespace velos::nav;

namespace {
const std::vector<Vec2> kDiamond{{0, -2}, {2, 0}, {0, 2}, {-2, 0}};
}

TEST(Polygon, ConvexMeansEveryTurnOneWayOnce) {
  EXPECT_TRUE(polygon_convex(kDiamond));
  EXPECT_TRUE(polygon_convex(std::vector<Vec2>(kDiamond.rbegin(), kDiamond.rend()))) << "clockwise too";
  EXPECT_TRUE(polygon_convex(std::vector<Vec2>{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_FALSE(polygon_convex(std::vector<Vec2>{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})) << "an L";
  EXPECT_FALSE(polygon_convex(std::vector<Vec2>{{0, 0}, {1, 0}, {2, 0}, {1, 1}})) << "three in a line";
  EXPECT_FALSE(polygon_convex(std::vector<Vec2>{{0, 0}, {1, 0}, {1, 0}, {0, 1}})) << "a vertex twice";
  EXPECT_FALSE(polygon_convex(std::vector<Vec2>{{0, 0}, {1, 0}})) << "two vertices";
  // A pentagram turns the same way at every vertex, twice round.
  EXPECT_FALSE(polygon_convex(std::vector<Vec2>{{0, 1}, {0.588, -0.809}, {-0.951, 0.309}, {0.951, 0.309}, {-0.588, -0.809}}));
}

TEST(Polygon, SimplifiedOutlinesDropRepeatsAndInLineVertices) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {2, 2}, {0, 2}, {0, 0}};
  const auto s = simplified_outline(square);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_TRUE(polygon_convex(s));
  EXPECT_DOUBLE_EQ(polygon_area(s), 4.0);
  EXPECT_EQ(simplified_outline(kDiamond).size(), 4u) << "nothing to drop";
  // A spike (a vertex that turns straight back) is not in line: it stays, and is not convex.
  EXPECT_FALSE(polygon_convex(simplified_outline(std::vector<Vec2>{{0, 0}, {2, 0}, {3, 0}, {2, 0}, {2, 2}})));
}

TEST(Polygon, SegmentsMeetTheDiamondWhereTheyShould) {
  EXPECT_TRUE(segment_meets_polygon(kDiamond, {-3, 0}, {3, 0})) << "across";
  EXPECT_TRUE(segment_meets_polygon(kDiamond, {0.1, 0.1}, {0.2, 0.2})) << "inside";
  EXPECT_TRUE(segment_meets_polygon(kDiamond, {0, 0}, {5, 5})) << "out of it";
  EXPECT_FALSE(segment_meets_polygon(kDiamond, {1.5, 1.5}, {3, 3})) << "beyond the edge, inside its bounds";
  EXPECT_FALSE(segment_meets_polygon(kDiamond, {1.6, 1.0}, {1.0, 1.6})) << "along the edge, just outside";
  EXPECT_TRUE(segment_meets_polygon(kDiamond, {2, 2}, {0, 0}));
  EXPECT_TRUE(segment_meets_box({-1, 0.5}, {3, 0.5}, {0, 0}, {1, 1}));
  EXPECT_FALSE(segment_meets_box({-1, 1.5}, {3, 1.5}, {0, 0}, {1, 1}));
  EXPECT_TRUE(segment_meets_box({0.5, 0.5}, {0.5, 0.5}, {0, 0}, {1, 1})) << "a point inside";
}

TEST(Polygon, BoxesMeetTheDiamondWhereTheyShould) {
  EXPECT_TRUE(polygon_meets_box(kDiamond, {-0.1, -0.1}, {0.1, 0.1})) << "a box inside";
  EXPECT_TRUE(polygon_meets_box(kDiamond, {-5, -5}, {5, 5})) << "a box round it";
  EXPECT_TRUE(polygon_meets_box(kDiamond, {1.9, -0.1}, {2.5, 0.1})) << "over a vertex";
  EXPECT_TRUE(polygon_meets_box(kDiamond, {0.9, 0.9}, {1.2, 1.2})) << "across an edge";
  EXPECT_FALSE(polygon_meets_box(kDiamond, {1.5, 1.5}, {2.0, 2.0})) << "in the corner of its bounds";
}
