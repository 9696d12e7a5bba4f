// The rooms a flooding fills (common/hazard/FloodingWater.cpp): a flooding file's water-depth
// columns become rows of the zones' time table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/hazard/FloodingWater.hpp"
#include "common/scene/SceneError.hpp"
#include "tests/support/Process.hpp"

namespace velos::hazard {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = test::fresh_dir("flooding-water") / name;
  std::ofstream(p) << text;
  return p;
}

TEST(FloodingWater, EachChangeOfDepthIsARowOfItsZone) {
  const auto rows = flooding_water_rows(write("f.csv",
                                              "# a flooding: the list, and two rooms filling\n"
                                              "t,heel_deg,trim_deg,water_depth_m:corridor,water_depth_m:stair\n"
                                              "0,0,0,0,0\n"
                                              "60,1,0,0.2,0\n"
                                              "120,2,0,0.2,0.5\n"
                                              "180,3,0,1.1,0\n"),
                                        {"corridor", "stair", "galley"});
  ASSERT_EQ(rows.size(), 4u) << "no row for a dry start, nor for a depth that holds";
  EXPECT_EQ(rows[0].t, 60.0);
  EXPECT_EQ(rows[0].zone, "corridor");
  EXPECT_EQ(rows[0].state, ZoneState::Slowed);
  EXPECT_EQ(rows[0].water_depth_m, 0.2);
  EXPECT_EQ(rows[0].line, 4);
  EXPECT_EQ(rows[1].zone, "stair");
  EXPECT_EQ(rows[1].t, 120.0);
  EXPECT_EQ(rows[2].t, 180.0);
  EXPECT_EQ(rows[2].zone, "corridor");
  EXPECT_EQ(rows[2].state, ZoneState::Impassable) << "deeper than the wading law's 0.9 m";
  EXPECT_EQ(rows[3].zone, "stair");
  EXPECT_EQ(rows[3].state, ZoneState::Passable) << "drained";
  EXPECT_TRUE(flooding_water_rows(write("g.csv", "t,heel_deg,trim_deg\n0,0,0\n"), {"corridor"}).empty());
}

TEST(FloodingWater, MistakesAreNamedWithTheirPlace) {
  struct Case {
    std::string text;
    int line;
    std::string says;
  };
  const std::vector<Case> cases{
      {"t,heel_deg,trim_deg,water_depth_m:galley\n0,0,0,0.1\n", 1, "no hazard zone 'galley'"},
      {"t,heel_deg,trim_deg,water_depth_m:corridor\n0,0,0,0.1\n30,0,0,-0.2\n", 3, "a negative water depth"},
      {"t,heel_deg,trim_deg,water_depth_m:corridor\n0,0,0,deep\n", 2, "deep"},
      {"t,heel_deg,trim_deg,water_depth_m:corridor,water_depth_m:corridor\n0,0,0,0.1,0.2\n", 1, "twice"},
  };
  for (const auto& c : cases) {
    try {
      flooding_water_rows(write("bad.csv", c.text), {"corridor"});
      ADD_FAILURE() << c.text << " was read";
    } catch (const scene::InputError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace velos::hazard
