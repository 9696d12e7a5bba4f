// The hazard example scenes/hazard-fire (docs/hazards.md), its deck a real mesh through assimp and
// Recast: a fire closes the nearer exit mid-run, smoke slows a corridor.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include "common/crowd/TiltedWalking.hpp"
#include "common/hazard/SmokeSpeed.hpp"
#include "common/hazard/WadingSpeed.hpp"
#include "common/nav/Polygon.hpp"
#include "common/scene/ScenarioRun.hpp"
#include "common/scene/SceneError.hpp"
#include "common/scene/SceneLoader.hpp"

namespace velos::scene {
namespace {

const std::string kScene = std::string(VELOS_SOURCE_DIR) + "/scenes/hazard-fire";

// The forward exit corridor's zone, as scene.yaml gives it.
bool in_zone(const Vec2& p) { return p.x() >= 13.0 && p.x() <= 19.0 && std::abs(p.y()) <= 1.2; }

struct Outcome {
  double last_arrival{0.0};
  std::size_t arrived{0}, rerouted{0}, cut_off{0};
  std::size_t in_zone_after_close{0};  ///< agent-ticks inside the closed zone
  std::set<std::uint32_t> arrived_aft;  ///< at the aft exit (x < -19 when arriving)
  std::vector<std::pair<double, double>> zone_factors;  ///< (time, speed factor) of walkers inside the zone
  std::set<std::uint32_t> entered_after;  ///< agents inside the zone after `after_s` who were not at `after_s`
  std::set<std::uint32_t> inside_at;      ///< agents inside the zone at `after_s`
  std::vector<Vec2> positions;          ///< at the end, by agent id
};

Outcome run_case(const std::string& case_name, double after_s = 1e9) {
  const Scene sc = load_scene(kScene, case_name, {});
  const World world = build_world(sc);
  scene::Run run = make_run(sc, world, sc.seed);
  Outcome o;
  std::vector<Vec2> last(run.sim.crowd().size());
  for (std::size_t i = 0; i < last.size(); ++i) last[run.sim.crowd().id[i]] = run.sim.crowd().position[i];
  run_to_end(sc, run, [&](const crowd::Simulation& sim) {
    const crowd::Crowd& cr = sim.crowd();
    for (const auto& e : sim.events()) {
      o.rerouted += e.kind == crowd::EventKind::Rerouted;
      o.cut_off += e.kind == crowd::EventKind::CutOff;
      if (e.kind == crowd::EventKind::Arrived) {
        ++o.arrived;
        o.last_arrival = sim.time();
        if (cr.position[sim.slot_of(e.agent)].x() < -19.0) o.arrived_aft.insert(e.agent);
      }
    }
    for (std::size_t i = 0; i < cr.size(); ++i) {
      // The tick's speed factors were found where its walkers stood at its start: last tick's end.
      const std::uint32_t id = cr.id[i];
      if (cr.status[i] != crowd::AgentStatus::Arrived && in_zone(last[id])) o.zone_factors.emplace_back(sim.time(), sim.speed_factors()[i]);
      last[id] = cr.position[i];
      if (cr.status[i] != crowd::AgentStatus::Arrived && in_zone(cr.position[i])) {
        if (std::abs(sim.time() - after_s) < 0.5 * sim.dt()) o.inside_at.insert(id);
        else if (sim.time() > after_s && !o.inside_at.count(id)) o.entered_after.insert(id);
      }
      if (cr.status[i] != crowd::AgentStatus::Arrived && in_zone(cr.position[i]) && sim.time() > 3.0) ++o.in_zone_after_close;
    }
  });
  o.positions = last;
  return o;
}

TEST(HazardScenes, AFireClosingTheNearerExitSendsEveryoneToTheOtherAndNobodyThroughIt) {
  const Outcome clear = run_case("clear");
  const Outcome fire = run_case("fire");
  ASSERT_EQ(clear.arrived, 40u);
  EXPECT_EQ(clear.rerouted, 0u);
  EXPECT_TRUE(clear.arrived_aft.empty()) << "without the fire everyone takes the nearer, forward exit";
  // The fire closes the corridor at 3 s, when nobody has reached it (they start at x <= 6 m and
  // walk at most 1.4 m/s): all 40 lose their route and are sent to the aft exit.
  EXPECT_EQ(fire.rerouted, 40u);
  EXPECT_EQ(fire.cut_off, 0u);
  EXPECT_EQ(fire.arrived, 40u);
  EXPECT_EQ(fire.arrived_aft.size(), 40u);
  EXPECT_EQ(fire.in_zone_after_close, 0u) << "agent-ticks inside the burning corridor";
  // The aft exit is farther: 20-28 m to walk instead of 14-22, plus the time walked the wrong way.
  EXPECT_GT(fire.last_arrival, clear.last_arrival + 4.0);
}

// Smoke at visibility 2 m fills the forward corridor at 8 s. Below the scene's 3 m nobody enters
// it while the aft exit is clear: those in it walk on, slowed by the law; the others turn back.
TEST(HazardScenes, SmokeSlowsTheWalkersInTheCorridorByTheStatedLawAndTurnsTheOthersAway) {
  const Outcome smoke = run_case("smoke", 8.0);
  const Outcome clear = run_case("clear");
  ASSERT_EQ(smoke.arrived, 40u);
  EXPECT_GT(smoke.inside_at.size(), 0u) << "the fastest are in the corridor at 8 s";
  EXPECT_EQ(smoke.rerouted + smoke.inside_at.size(), 40u) << "everyone else is sent to the aft exit";
  EXPECT_EQ(smoke.cut_off, 0u);
  EXPECT_TRUE(smoke.entered_after.empty()) << smoke.entered_after.size() << " walked into the smoke after 8 s";
  EXPECT_EQ(smoke.arrived_aft.size(), smoke.rerouted);
  // Visibility 2 m: K = 3 / 2 = 1.5 1/m, factor 1 - (0.057 / 0.706) 1.5 = 0.8789 on flat, still water.
  const double expected = hazard::SmokeSpeedLaw{}.factor(hazard::extinction_from_visibility(2.0));
  std::size_t smoky = 0;
  for (const auto& [t, f] : smoke.zone_factors) {
    if (t > 8.0 + 1e-9) {
      ++smoky;
      ASSERT_DOUBLE_EQ(f, expected) << "at " << t << " s";
    } else {
      ASSERT_EQ(f, 1.0) << "at " << t << " s, before the smoke";
    }
  }
  EXPECT_GT(smoky, 0u);
  ASSERT_FALSE(clear.zone_factors.empty());
  for (const auto& [t, f] : clear.zone_factors) ASSERT_EQ(f, 1.0);
  EXPECT_GT(smoke.last_arrival, clear.last_arrival);
}

// 0.3 m of water in the forward corridor: walkers there at the wading law's factor, 1 - 0.417 x
// 0.3 / 0.35 = 0.643; nobody turns back (water is not avoided).
TEST(HazardScenes, WaterSlowsTheWalkersInTheCorridorByTheWadingLaw) {
  const Outcome water = run_case("water");
  ASSERT_EQ(water.arrived, 40u);
  EXPECT_EQ(water.rerouted, 0u);
  const double expected = hazard::WadingSpeedLaw{}.factor(0.3);
  EXPECT_NEAR(expected, 0.6426, 1e-4);
  ASSERT_FALSE(water.zone_factors.empty());
  for (const auto& [t, f] : water.zone_factors) ASSERT_DOUBLE_EQ(f, expected) << "at " << t << " s";
  EXPECT_GT(water.last_arrival, run_case("clear").last_arrival);
}

TEST(HazardScenes, ARunWithHazardsIsDeterministic) {
  const Outcome a = run_case("fire"), b = run_case("fire");
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << "agent " << i;
  EXPECT_EQ(a.last_arrival, b.last_arrival);
}

// The world's navigation is shared by the runs of a thread one after the other: a run without
// the fire after one with it must find the forward exit open again.
TEST(HazardScenes, TheNextRunOnTheSameWorldStartsWithTheZonesOpen) {
  const Scene sc = load_scene(kScene, "fire", {});
  const World world = build_world(sc);
  scene::Run first = make_run(sc, world, 1);
  run_to_end(sc, first);
  EXPECT_EQ(first.hazards->state("fwd-corridor"), hazard::ZoneState::Impassable);
  ASSERT_EQ(first.hazards->log().size(), 1u);
  EXPECT_EQ(first.hazards->log()[0].rerouted, 40u);
  scene::Run second = make_run(sc, world, 1);
  EXPECT_EQ(second.hazards->state("fwd-corridor"), hazard::ZoneState::Passable);
  EXPECT_TRUE(world.navigation->plan(1, Vec2(0.0, 0.0), Vec2(21.0, 0.0)).has_value());
}

// The flooding case lists the ship to starboard, 0 to 10 deg over the first 20 s (flooding.csv).
// Walking forward, everyone walks across the slope: the static-heel table's `across` factor.
TEST(HazardScenes, AFloodingListSlowsEveryoneAsTheStaticHeelDataSays) {
  const Scene sc = load_scene(kScene, "flooding", {});
  const World world = build_world(sc);
  scene::Run run = make_run(sc, world, sc.seed);
  const crowd::TiltedWalking data = crowd::load_tilted_walking(std::string(VELOS_SOURCE_DIR) + "/scenes/data/walking-on-tilted-decks.yaml");
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<double> at_5, at_10;  // factors of walkers heading within 10 deg of forward
  double roll_at_20 = 0.0;
  run_to_end(sc, run, [&](const crowd::Simulation& sim) {
    const double t0 = sim.time() - sim.dt();  // the tick's factors are from its start
    if (std::abs(t0 - 20.0) < 1e-9) roll_at_20 = sim.ship().rotation.x();
    const bool five = std::abs(t0 - 10.0) < 0.5 * sim.dt(), ten = t0 > 20.0 - 1e-9 && t0 < 25.0;
    if (!five && !ten) return;
    const crowd::Crowd& cr = sim.crowd();
    for (std::size_t i = 0; i < cr.size(); ++i) {
      const Vec2 v = cr.velocity[i];
      if (cr.status[i] != crowd::AgentStatus::Moving || v.norm() < 0.3 || std::abs(std::atan2(v.y(), v.x())) > 10.0 * kDeg) continue;
      (five ? at_5 : at_10).push_back(sim.speed_factors()[i]);
    }
  });
  EXPECT_NEAR(roll_at_20, 10.0 * kDeg, 1e-12) << "positive heel is positive roll (starboard down)";
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  ASSERT_GE(at_5.size(), 10u);
  ASSERT_GE(at_10.size(), 50u);
  // Within 10 deg of across the slope a walker's own slope is at most atan(tan 10 sin 10) = 1.75
  // deg up or down (a factor 0.965-1 on the table's): the median sits on the table within 0.01.
  EXPECT_NEAR(median(at_5), data.across(5.0 * kDeg), 0.01);
  EXPECT_NEAR(median(at_10), data.across(10.0 * kDeg), 0.01);
  EXPECT_LT(data.across(10.0 * kDeg), 0.95) << "the data must slow walkers at 10 deg for this test to mean anything";
  // Each factor: the table's, for a heading within 15 deg of forward (the factor is found from the
  // heading at the tick's start, the filter above sees the one at its end). The dynamic factor is
  // 1: a list that grows over 20 s barely accelerates anyone.
  const double tilt = 10.0 * kDeg, off = 15.0 * kDeg;
  const double lowest = data.uphill(std::atan(std::tan(tilt) * std::sin(off))) * data.across(tilt);
  const double highest = data.across(std::atan(std::tan(tilt) * std::cos(off)));
  for (double f : at_10) {
    EXPECT_GE(f, lowest - 1e-9);
    EXPECT_LE(f, highest + 1e-9);
  }
}

// A zone given as a convex polygon: a diamond across the forward corridor (its tips 1.6 m off the
// centreline, past the corridor's 1 m walls). Closed at 3 s, it sends everyone aft as the box does,
// and nobody is inside it after.
TEST(HazardScenes, APolygonZoneClosesLikeABoxAndNobodyEntersIt) {
  const std::vector<Vec2> diamond{{13, 0}, {16, -1.6}, {19, 0}, {16, 1.6}};
  const Scene sc = load_scene(kScene, "fire", {"hazards.zones=[{name: fwd-corridor, deck: 1, polygon: [[13, 0], [16, -1.6], [19, 0], [16, 1.6]]}]"});
  ASSERT_EQ(sc.hazards.zones.size(), 1u);
  EXPECT_EQ(sc.hazards.zones[0].outline.size(), 4u);
  EXPECT_EQ(sc.hazards.zones[0].min, Vec2(13, -1.6));
  EXPECT_EQ(sc.hazards.zones[0].max, Vec2(19, 1.6));
  EXPECT_GT(nav::polygon_area(sc.hazards.zones[0].outline), 0.0) << "kept counter-clockwise";
  const World world = build_world(sc);
  scene::Run run = make_run(sc, world, sc.seed);
  std::size_t rerouted = 0, inside_after = 0, arrived_aft = 0;
  run_to_end(sc, run, [&](const crowd::Simulation& sim) {
    const crowd::Crowd& cr = sim.crowd();
    for (const auto& e : sim.events()) {
      rerouted += e.kind == crowd::EventKind::Rerouted;
      if (e.kind == crowd::EventKind::Arrived && cr.position[sim.slot_of(e.agent)].x() < -19.0) ++arrived_aft;
    }
    for (std::size_t i = 0; i < cr.size(); ++i)
      if (sim.time() > 3.0 && cr.status[i] != crowd::AgentStatus::Arrived && nav::polygon_contains(diamond, cr.position[i])) ++inside_after;
  });
  EXPECT_EQ(rerouted, 40u);
  EXPECT_EQ(arrived_aft, 40u);
  EXPECT_EQ(inside_after, 0u) << "agent-ticks inside the closed diamond";
  EXPECT_TRUE(run.sim.all_arrived());
}

// A zone is a box, a convex polygon or a convex area of the scene: anything else is refused with
// where and what was expected.
TEST(HazardScenes, ZoneShapesAreCheckedWhenTheSceneLoads) {
  const Scene by_area = load_scene(kScene, "clear", {"hazards.zones=[{name: lounge-fwd, area: start}]"});
  ASSERT_EQ(by_area.hazards.zones.size(), 1u);
  EXPECT_EQ(by_area.hazards.zones[0].deck, 1);
  EXPECT_EQ(by_area.hazards.zones[0].outline.size(), 4u);
  EXPECT_EQ(by_area.hazards.zones[0].max, Vec2(6, 5));
  EXPECT_TRUE(by_area.hazards.zones[0].contains({0, 0}));
  EXPECT_FALSE(by_area.hazards.zones[0].contains({7, 0}));
  // Closed on its first vertex, with a vertex in the middle of an edge: the same square.
  const Scene closed = load_scene(kScene, "clear", {"hazards.zones=[{name: z, deck: 1, polygon: [[13, -1], [16, -1], [19, -1], [19, 1], [13, 1], [13, -1]]}]"});
  EXPECT_EQ(closed.hazards.zones[0].outline.size(), 4u);
  struct Bad {
    std::string zones, says;
  };
  const std::vector<Bad> bad{
      {"[{name: z, deck: 1, polygon: [[13, 0], [16, -1.6], [14, 0], [19, 0], [16, 1.6]]}]", "polygon is not convex"},
      {"[{name: z, deck: 1, polygon: [[13, 0], [16, -1.6]]}]", "fewer than 3 vertices"},
      {"[{name: z, deck: 1, min: [13, -1], max: [19, 1], polygon: [[13, 0], [16, -1.6], [19, 0]]}]", "more than one shape"},
      {"[{name: z, deck: 1}]", "has no shape"},
      {"[{name: z, area: galley}]", "no area 'galley'"},
      {"[{name: z, deck: 2, area: start}]", "deck 2 is not a deck of the geometry"},
      {"[{name: 'a,b', deck: 1, min: [13, -1], max: [19, 1]}]", "has a comma"},
  };
  for (const auto& b : bad) {
    try {
      load_scene(kScene, "clear", {"hazards.zones=" + b.zones});
      ADD_FAILURE() << b.zones << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(b.says), std::string::npos) << b.zones << ": " << e.what();
    }
  }
}

// A flooding that fills the forward corridor: 0.3 m of water from the start (everyone in it wades
// at the law's 0.643), then 1.2 m at 10 s (impassable: whoever is not in it is rerouted aft).
TEST(HazardScenes, AFloodingFillsARoomThroughItsWaterDepthColumn) {
  const auto file = std::filesystem::temp_directory_path() / ("velos-flooding-water-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "t,heel_deg,trim_deg,water_depth_m:fwd-corridor\n0,0,0,0.3\n10,0,0,1.2\n";
  const Scene sc = load_scene(kScene, "flooding", {"hazards.flooding=" + file.string()});
  ASSERT_EQ(sc.hazards.changes.size(), 2u);
  const World world = build_world(sc);
  scene::Run run = make_run(sc, world, sc.seed);
  std::size_t rerouted = 0;
  run_to_end(sc, run, [&](const crowd::Simulation& sim) {
    for (const auto& e : sim.events()) rerouted += e.kind == crowd::EventKind::Rerouted;
  });
  const auto& log = run.hazards->log();
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].state, hazard::ZoneState::Slowed);
  EXPECT_DOUBLE_EQ(log[0].speed_factor, hazard::WadingSpeedLaw{}.factor(0.3));
  EXPECT_EQ(log[1].state, hazard::ZoneState::Impassable);
  EXPECT_DOUBLE_EQ(log[1].t, 10.0);
  EXPECT_EQ(rerouted, log[1].rerouted);
  EXPECT_GT(log[1].rerouted, 20u) << "most had not reached the corridor at 10 s";
  std::filesystem::remove(file);
}

TEST(HazardScenes, AFloodingFileWithAnAngleOutOfRangeIsRefused) {
  const auto file = std::filesystem::temp_directory_path() / ("velos-flooding-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "t,heel_deg,trim_deg\n0,0,0\n60,35,0\n";
  try {
    load_scene(kScene, "flooding", {"hazards.flooding=" + file.string()});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("|heel| <= 30 deg"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace velos::scene
