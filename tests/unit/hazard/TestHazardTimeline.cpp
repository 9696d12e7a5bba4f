// The hazard time table's reader and the smoke speed law (docs/hazards.md).
#include <gtest/gtest.h>

#include "common/hazard/HazardTimeline.hpp"
#include "common/hazard/SmokeSpeed.hpp"
#include "common/hazard/WadingSpeed.hpp"
#include "common/scene/SceneError.hpp"
#include "tests/support/TempFiles.hpp"

namespace velos::hazard {
namespace {

using scene::InputError;

const std::vector<std::string> kZones = {"corridor", "stair-fwd"};

std::vector<ZoneChange> load(const std::string& name, const std::string& text) {
  return load_timeline(test::temp_file("hazards", name, text), kZones);
}

InputError load_error(const std::string& name, const std::string& text) {
  try {
    load(name, text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << name;
  return InputError("", 0, 0, "", "");
}

TEST(HazardTimeline, ReadsRowsSortedByTimeKeepingFileOrderForEqualTimes) {
  const auto rows = load("good",
                         "# a comment\n"
                         "t,area,state,speed_factor,visibility_m,water_depth_m\n"
                         "\n"
                         "240,stair-fwd,impassable,,,\n"
                         "60, corridor ,slowed,0.5,,0\n"
                         "60,corridor,slowed,,4.0,\n"
                         "300,corridor,passable,,,\n"
                         "400,stair-fwd,slowed,,,0.3\n");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[4].water_depth_m, 0.3);
  EXPECT_EQ(rows[4].state, ZoneState::Slowed);
  EXPECT_EQ(rows[0].t, 60.0);
  EXPECT_EQ(rows[0].zone, "corridor");
  EXPECT_EQ(rows[0].state, ZoneState::Slowed);
  EXPECT_EQ(rows[0].speed_factor, 0.5);
  EXPECT_FALSE(std::isfinite(rows[0].visibility_m));
  EXPECT_EQ(rows[0].line, 5);
  EXPECT_EQ(rows[1].visibility_m, 4.0);
  EXPECT_EQ(rows[1].speed_factor, 1.0);
  EXPECT_EQ(rows[1].line, 6);
  EXPECT_EQ(rows[2].state, ZoneState::Impassable);
  EXPECT_EQ(rows[2].zone, "stair-fwd");
  EXPECT_EQ(rows[3].state, ZoneState::Passable);
}

TEST(HazardTimeline, TheOptionalColumnsMayBeLeftOut) {
  const auto rows = load("short", "area,t,state\nstair-fwd,10,impassable\n");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].t, 10.0);
}

TEST(HazardTimeline, BadRowsNameTheirLineAndColumn) {
  const std::string header = "t,area,state,speed_factor,visibility_m,water_depth_m\n";
  struct Case {
    const char* name;
    std::string text;
    int line, column;
    const char* says;
  };
  const Case cases[] = {
      {"unknown-zone", header + "10,galley,impassable,,,\n", 2, 4, "no hazard zone 'galley'"},
      {"unknown-state", header + "10,corridor,burning,,,\n", 2, 13, "unknown state 'burning'"},
      {"negative-time", header + "-1,corridor,impassable,,,\n", 2, 1, "negative"},
      {"not-a-number", header + "ten,corridor,impassable,,,\n", 2, 1, "not a finite number"},
      {"factor-range", header + "10,corridor,slowed,1.5,,\n", 2, 20, "out of range"},
      {"factor-not-slowed", header + "10,corridor,passable,0.5,,\n", 2, 22, "speed factor below 1"},
      {"slowed-without-why", header + "10,corridor,slowed,,,\n", 2, 13, "without speed_factor, visibility_m or water_depth_m"},
      {"zero-visibility", header + "10,corridor,slowed,,0,\n", 2, 21, "not positive"},
      {"deep-water", header + "10,corridor,slowed,0.5,,1.2\n", 2, 25, "walking is modelled to 0.9 m"},
      {"passable-water", header + "10,corridor,passable,,,0.2\n", 2, 24, "water in a passable zone"},
      {"field-count", header + "10,corridor,impassable\n", 2, 0, "3 fields"},
      {"unknown-column", "t,area,state,smoke\n", 1, 14, "unknown column 'smoke'"},
      {"missing-column", "t,state\n", 1, 1, "no column 'area'"},
  };
  for (const auto& c : cases) {
    const InputError e = load_error(c.name, c.text);
    EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
    if (c.column > 0) {
      EXPECT_EQ(e.column(), c.column) << c.name << ": " << e.what();
    }
    EXPECT_TRUE(test::mentions(e, c.says)) << c.name << ": " << e.what();
  }
}

TEST(HazardTimeline, AFileWithoutAHeaderOrMissingIsAnError) {
  EXPECT_TRUE(test::mentions(load_error("empty", "# nothing\n\n"), "no header line"));
  EXPECT_THROW(load_timeline("/nonexistent/hazards.csv", kZones), InputError);
}

// Frantzich & Nilsson as FDS+Evac applies it: 1 - (0.057 / 0.706) K, floored at 0.1.
TEST(SmokeSpeed, FollowsTheLinearLawAndItsFloor) {
  const SmokeSpeedLaw law;
  EXPECT_EQ(law.factor(0.0), 1.0);
  EXPECT_NEAR(law.factor(1.0), 1.0 - 0.057 / 0.706, 1e-15);
  EXPECT_NEAR(law.factor(1.5), 1.0 - 0.057 / 0.706 * 1.5, 1e-15);
  EXPECT_NEAR(law.factor(0.706 / 0.057 * 0.5), 0.5, 1e-12);  // half speed at K = 6.19 1/m
  EXPECT_EQ(law.factor(11.2), 0.1);                          // the floor from K = 11.15 1/m
  EXPECT_EQ(law.factor(100.0), 0.1);
  EXPECT_EQ(extinction_from_visibility(2.0), 1.5);           // S = 3 / K
}

// Li et al. (2026): 41.7% slower at 0.35 m (the mean of men and women), linear to it, flat after.
TEST(WadingSpeed, IsLinearToTheMeasuredDepthThenFlat) {
  const WadingSpeedLaw law;
  EXPECT_EQ(law.factor(0.0), 1.0);
  EXPECT_NEAR(law.factor(0.35), 1.0 - (0.386 + 0.448) / 2.0, 1e-12);
  EXPECT_NEAR(law.factor(0.175), 1.0 - 0.417 / 2.0, 1e-12);
  EXPECT_EQ(law.factor(0.6), law.factor(0.35));
  EXPECT_EQ(law.factor(0.9), law.factor(0.35));
}

}  // namespace
}  // namespace velos::hazard
