// FDS device output to a hazard time table (docs/hazards.md, "From FDS"), on a small file written
// by hand in FDS's layout (tests/data/hazard).
#include <gtest/gtest.h>

#include <sstream>

#include "common/hazard/FdsDevices.hpp"
#include "common/scene/SceneError.hpp"
#include "tests/support/TempFiles.hpp"

namespace velos::hazard {
namespace {

using scene::InputError;

const std::string kData = std::string(VELOS_SOURCE_DIR) + "/tests/data/hazard/";

FdsConversion with_temperature(double c) {
  FdsConversion o;
  o.impassable_temperature_c = c;
  return o;
}

TEST(FdsDevices, ReadsTheTwoHeaderRowsAndTheColumns) {
  const FdsDevices d = read_fds_devices(kData + "corridor_devc.csv");
  EXPECT_EQ(d.ids, (std::vector<std::string>{"T_CORR", "VIS_CORR", "K_STAIR"}));
  EXPECT_EQ(d.units, (std::vector<std::string>{"C", "m", "1/m"}));
  EXPECT_EQ(d.time, (std::vector<double>{0, 10, 20, 30, 40}));
  EXPECT_EQ(d.values[2][4], 1.5);
}

// corridor: passable while the visibility is FDS's 30 m cap; slowed at 8 m, then 2 m; impassable
// when 120 C passes the 100 C given. stair: K 0.1 gives 3/0.1 = 30 m, still clear; K 0.5, 6 m;
// K 0.51 (5.88 m) moves less than 5%, no row; K 1.5, 2 m.
TEST(FdsDevices, EachZoneTakesItsWorstDeviceAndARowWhenItsStateChanges) {
  const auto rows = convert_fds(read_fds_devices(kData + "corridor_devc.csv"), read_fds_map(kData + "corridor_map.csv"),
                                kData + "corridor_map.csv", with_temperature(100.0));
  struct Want {
    double t;
    const char* zone;
    ZoneState state;
    double visibility;
  };
  const double clear = std::numeric_limits<double>::infinity();
  const Want want[] = {{0, "corridor", ZoneState::Passable, clear}, {0, "stair", ZoneState::Passable, clear},
                       {20, "corridor", ZoneState::Slowed, 8.0},     {20, "stair", ZoneState::Slowed, 6.0},
                       {30, "corridor", ZoneState::Slowed, 2.0},     {40, "corridor", ZoneState::Impassable, 1.0},
                       {40, "stair", ZoneState::Slowed, 2.0}};
  ASSERT_EQ(rows.size(), std::size(want));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].t, want[k].t) << k;
    EXPECT_EQ(rows[k].zone, want[k].zone) << k;
    EXPECT_EQ(rows[k].state, want[k].state) << k;
    if (std::isfinite(want[k].visibility)) EXPECT_NEAR(rows[k].visibility_m, want[k].visibility, 1e-12) << k;
    else EXPECT_FALSE(std::isfinite(rows[k].visibility_m)) << k;
  }
  // What it writes, a scene reads back as the same table.
  std::ostringstream out;
  write_timeline(out, rows);
  const auto back = load_timeline(test::temp_file("fds", "timeline", out.str()), {"corridor", "stair"});
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].t, rows[k].t);
    EXPECT_EQ(back[k].zone, rows[k].zone);
    EXPECT_EQ(back[k].state, rows[k].state);
    EXPECT_EQ(std::isfinite(back[k].visibility_m), std::isfinite(rows[k].visibility_m));
    if (std::isfinite(rows[k].visibility_m)) {
      EXPECT_NEAR(back[k].visibility_m, rows[k].visibility_m, 1e-3 * rows[k].visibility_m);
    }
  }
}

TEST(FdsDevices, MistakesInTheMapOrTheFileAreNamed) {
  const FdsDevices d = read_fds_devices(kData + "corridor_devc.csv");
  auto convert_error = [&](const std::string& name, const std::string& map, const FdsConversion& o) {
    const auto file = test::temp_file("fds", name, map);
    try {
      convert_fds(d, read_fds_map(file), file.string(), o);
    } catch (const InputError& e) {
      return std::pair{e.line(), std::string(e.what())};
    }
    return std::pair{-1, std::string()};
  };
  auto [line, what] = convert_error("units", "device,zone,quantity\nVIS_CORR,corridor,extinction\n", with_temperature(100));
  EXPECT_EQ(line, 2);
  EXPECT_NE(what.find("is in 'm'"), std::string::npos) << what;
  std::tie(line, what) = convert_error("unknown", "device,zone,quantity\nHRR,corridor,temperature\n", with_temperature(100));
  EXPECT_NE(what.find("HRR is not in"), std::string::npos) << what;
  std::tie(line, what) = convert_error("no-threshold", "device,zone,quantity\nT_CORR,corridor,temperature\n", FdsConversion{});
  EXPECT_NE(what.find("--impassable-temperature"), std::string::npos) << what;
  std::tie(line, what) = convert_error("quantity", "device,zone,quantity\nT_CORR,corridor,heat\n", FdsConversion{});
  EXPECT_NE(what.find("unknown quantity 'heat'"), std::string::npos) << what;

  auto read_error = [](const std::string& name, const std::string& text) {
    try {
      read_fds_devices(test::temp_file("fds", name, text));
    } catch (const InputError& e) {
      return std::pair{e.line(), std::string(e.what())};
    }
    return std::pair{-1, std::string()};
  };
  std::tie(line, what) = read_error("no-units", "Time,T\n0,20\n");
  EXPECT_EQ(line, 1);
  EXPECT_NE(what.find("starts with 'Time'"), std::string::npos) << what;
  std::tie(line, what) = read_error("back-in-time", "s,C\nTime,T\n0,20\n10,21\n5,22\n");
  EXPECT_EQ(line, 5);
  EXPECT_NE(what.find("does not increase"), std::string::npos) << what;
  std::tie(line, what) = read_error("short-row", "s,C,m\nTime,T,V\n0,20\n");
  EXPECT_EQ(line, 3);
  std::tie(line, what) = read_error("quoted", "\"s\",\"C\"\n\"Time\",\"T\"\n0, 2.0E+01\n");
  EXPECT_EQ(line, -1) << "quotes and spaces around fields are FDS's and are accepted: " << what;
}

}  // namespace
}  // namespace velos::hazard
