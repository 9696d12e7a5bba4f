// IMO MSC.1/Circ.1533 Annex 3 Appendix 2, tests 2 and 3: a stair 10 m along its slope walked at
// 1 m/s, up and down, takes 10 s; and a route across two decks by the stair, on real meshes.
#include <gtest/gtest.h>

#include <memory>

#include "common/crowd/Simulation.hpp"
#include "common/nav/DeckNavigation.hpp"
#include "tests/support/DeckMeshes.hpp"
#include "tests/support/Process.hpp"

using namespace velos;
using namespace velos::crowd;
namespace fs = std::filesystem;

namespace {

fs::path floor_obj(const fs::path& dir, const std::string& name, double z) {
  return velos::test::write_deck_obj(dir / name, {{0, 0, 20, 4}}, {}, z);
}

// Deck 1 at z = 0, deck 2 at z = 3; a stair 10 m along its slope from (15, 2) on deck 1 up to
// (19, 2) on deck 2.
std::unique_ptr<nav::DeckNavigation> two_decks() {
  const auto dir = velos::test::fresh_dir("imo-stairs");
  nav::Topology topo;
  topo.stairs.push_back({"main stair", 1, 2, {15, 2}, {19, 2}, 10.0, 2.0});
  std::vector<nav::DeckGeometry> decks;
  decks.push_back(nav::build_deck(1, 0.0, nav::load_mesh(floor_obj(dir, "d1.obj", 0.0)), nav::NavMeshParams{}, {}));
  decks.push_back(nav::build_deck(2, 3.0, nav::load_mesh(floor_obj(dir, "d2.obj", 3.0)), nav::NavMeshParams{}, {}));
  return std::make_unique<nav::DeckNavigation>(std::move(decks), topo);
}

Mind walking() {
  Mind m;
  WeightedBehaviour path{BehaviourKind::PathFollowing, 1.0, {}};
  WeightedBehaviour contain{BehaviourKind::Containment, 1.0, {}};
  contain.params.radius = 0.3;
  m.behaviours = {path, contain};
  return m;
}

// Ticks from the start until the agent steps off the stair onto `deck`.
double time_to_step_off(const nav::DeckNavigation& nav, AgentSpec a, std::uint16_t deck) {
  Crowd c;
  c.add(a);
  SimulationConfig cfg;
  cfg.dt = 0.05;
  Simulation sim(std::move(c), {walking()}, std::make_shared<ship::StillWater>(), cfg, &nav);
  double entered = -1.0;
  while (sim.time() < 60.0) {
    sim.step();
    if (entered < 0 && sim.crowd().on_stair[0] != kNoStair) entered = sim.time() - sim.dt();
    if (sim.crowd().deck[0] == deck) return sim.time() - entered;
  }
  return -1.0;
}

}  // namespace

TEST(ImoStairs, TestTwoUpTenMetresAtOneMetrePerSecondTakesTenSeconds) {
  const auto nav = two_decks();
  AgentSpec a;
  a.position = Vec2(15, 2);
  a.deck = 1;
  a.goal = Vec2(10, 2);
  a.goal_deck = 2;
  a.stairs_up_speed = 1.0;
  const double up = time_to_step_off(*nav, a, 2);
  RecordProperty("time_s", std::to_string(up));
  EXPECT_NEAR(up, 10.0, 0.05 + 1e-9);  // one tick of 0.05 s
}

TEST(ImoStairs, TestThreeDownTenMetresAtOneMetrePerSecondTakesTenSeconds) {
  const auto nav = two_decks();
  AgentSpec a;
  a.position = Vec2(19, 2);
  a.deck = 2;
  a.goal = Vec2(10, 2);
  a.goal_deck = 1;
  a.stairs_down_speed = 1.0;
  const double down = time_to_step_off(*nav, a, 1);
  RecordProperty("time_s", std::to_string(down));
  EXPECT_NEAR(down, 10.0, 0.05 + 1e-9);
}

// From (2, 2) on deck 1 to (2, 2) on deck 2: 13 m to the stair, 10 m up it, 17 m back on deck 2.
TEST(ImoStairs, RouteAcrossDecksTakesTheStair) {
  const auto nav = two_decks();
  Crowd c;
  AgentSpec a;
  a.position = Vec2(2, 2);
  a.deck = 1;
  a.goal = Vec2(2, 2);
  a.goal_deck = 2;
  a.max_speed = 1.0;
  a.stairs_up_speed = 0.5;
  c.add(a);
  Simulation sim(std::move(c), {walking()}, std::make_shared<ship::StillWater>(), SimulationConfig{}, nav.get());
  while (!sim.all_arrived() && sim.time() < 120.0) sim.step();
  ASSERT_TRUE(sim.all_arrived());
  EXPECT_EQ(sim.crowd().deck[0], 2);
  // 13 + 17 m at 1 m/s (less the arrival radius and the landing reach) plus 10 m at 0.5 m/s; lags of a few tau.
  const double ideal = (13.0 - 0.5) + 20.0 + (17.0 - 0.5);
  EXPECT_GT(sim.crowd().arrival_time[0], ideal - 0.5);
  EXPECT_LT(sim.crowd().arrival_time[0], ideal + 3.0);
}

// Across decks the route is the shortest over the stairs, not the stair that looks best one deck
// ahead. Decks 1, 2 and 3 (each 20 m x 4 m); stair 0 joins 1 and 2 ((2, 2) below, (17, 2) above),
// stair 1 joins 2 and 3 ((3, 2) below, (10, 2) above), both 5 m. From (15, 2) on deck 2 to (2, 2)
// on deck 3: going down stair 0 lands right under the goal (2 m + 5 m, and 0 m in a straight line
// to it), but from deck 1 the only way on is back up; the way up stair 1 is 12 + 5 + 8 = 25 m.
TEST(ImoStairs, RoutesAcrossDecksTakeTheShortestWayOverTheStairs) {
  const auto dir = velos::test::fresh_dir("stair-graph");
  nav::Topology topo;
  topo.stairs.push_back({"down", 1, 2, {2, 2}, {17, 2}, 5.0, 1.2});
  topo.stairs.push_back({"up", 2, 3, {3, 2}, {10, 2}, 5.0, 1.2});
  std::vector<nav::DeckGeometry> decks;
  for (std::uint16_t d = 1; d <= 3; ++d) {
    const double z = 3.0 * (d - 1);
    decks.push_back(nav::build_deck(d, z, nav::load_mesh(floor_obj(dir, "d" + std::to_string(d) + ".obj", z)), nav::NavMeshParams{}, {}));
  }
  const nav::DeckNavigation nav(std::move(decks), topo);
  const auto from_2 = nav.plan_leg(2, {15, 2}, 3, {2, 2});
  ASSERT_TRUE(from_2.has_value());
  EXPECT_EQ(from_2->stair, 1);
  EXPECT_NEAR((from_2->corners.back() - Vec2(3, 2)).norm(), 0.0, 1e-6);
  // From deck 1 the way is two stairs: up stair 0, then stair 1.
  const auto from_1 = nav.plan_leg(1, {5, 2}, 3, {2, 2});
  ASSERT_TRUE(from_1.has_value());
  EXPECT_EQ(from_1->stair, 0);
  // No way to a deck no stair reaches.
  EXPECT_FALSE(nav.plan_leg(1, {5, 2}, 4, {2, 2}).has_value());
}
