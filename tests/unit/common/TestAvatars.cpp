#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "common/crowd/Simulation.hpp"
#include "common/math/Random.hpp"
#include "common/ship/MotionSource.hpp"

// Avatars: agents moved by a participant, seen and avoided by the crowd like anyone else.

using namespace velos;
using namespace velos::crowd;

namespace {

Mind walking_mind() {
  Mind m;
  WeightedBehaviour seek{BehaviourKind::Arrive, 1.0, {}};
  seek.params.radius = 1.0;
  WeightedBehaviour sep{BehaviourKind::Separation, 1.0, {}};
  sep.params.radius = 0.8;
  m.behaviours = {seek, sep};
  m.arrival_radius = 0.5;
  return m;
}

/// Five people in single file along y = 0 walking from x = 0 to x = 20, through (10, 0).
Crowd single_file() {
  Crowd c;
  for (int i = 0; i < 5; ++i) {
    AgentSpec a;
    a.position = Vec2(-2.0 * i, 0.0);
    a.goal = Vec2(20.0, 0.0);
    a.max_speed = 1.2;
    c.add(a);
  }
  return c;
}

SimulationConfig config(double body_radius = 0.0) {
  SimulationConfig c;
  c.dt = 0.05;
  c.body_radius = body_radius;
  return c;
}

/// The closest any walker comes to `p` while walking to the end.
double closest_approach(Simulation& sim, const Vec2& p, std::uint32_t skip = ~0u) {
  double closest = 1e9;
  while (!sim.all_arrived() && sim.time() < 60.0) {
    sim.step();
    const Crowd& c = sim.crowd();
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c.id[i] != skip && c.status[i] == AgentStatus::Moving) closest = std::min(closest, (c.position[i] - p).norm());
  }
  return closest;
}

AgentSpec avatar_at(const Vec2& p) {
  AgentSpec s;
  s.position = p;
  s.max_speed = 1.5;
  return s;
}

}  // namespace

// A standing avatar on their line: without it the walkers pass over the spot; with it they walk
// round it, never nearer than two body radii (0.2 m each), and all still arrive.
TEST(Avatars, StandingAvatarIsAvoided) {
  const Vec2 spot(10.0, 0.02);  // a hair off the line, so they pass it on one side
  Simulation without(single_file(), {walking_mind()}, std::make_shared<ship::StillWater>(), config(0.2));
  EXPECT_LT(closest_approach(without, spot), 0.1);

  Simulation with(single_file(), {walking_mind()}, std::make_shared<ship::StillWater>(), config(0.2));
  const std::uint32_t id = with.add_avatar(avatar_at(spot));
  EXPECT_EQ(id, 5u);
  EXPECT_GT(closest_approach(with, spot, id), 0.4 - 1e-6);
  EXPECT_TRUE(with.all_arrived()) << "an avatar does not count among those who must arrive";
  EXPECT_EQ(with.crowd().arrived_count(), 5u);
}

// Velocity commands are clipped to the avatar's speed; a target is walked to and held.
TEST(Avatars, FollowsVelocityAndTargetCommands) {
  Simulation sim(Crowd{}, {walking_mind()}, std::make_shared<ship::StillWater>(), config());
  const auto id = sim.add_avatar(avatar_at(Vec2::Zero()));
  sim.set_avatar_command(id, {AvatarCommand::Mode::Velocity, Vec2(10.0, 0.0)});
  for (int k = 0; k < 20; ++k) sim.step();  // 1 s
  EXPECT_NEAR(sim.crowd().position[sim.slot_of(id)].x(), 1.5, 1e-9);
  sim.set_avatar_command(id, {AvatarCommand::Mode::Target, Vec2(1.5, 3.0)});
  for (int k = 0; k < 100; ++k) sim.step();  // 5 s: 3 m at 1.5 m/s, slowing over the last metre
  EXPECT_NEAR((sim.crowd().position[sim.slot_of(id)] - Vec2(1.5, 3.0)).norm(), 0.0, 0.06);
  EXPECT_EQ(sim.crowd().status[sim.slot_of(id)], AgentStatus::Moving);
  EXPECT_THROW(sim.set_avatar_command(id, {AvatarCommand::Mode::Velocity, Vec2(std::nan(""), 0.0)}), std::invalid_argument);
  EXPECT_THROW(sim.set_avatar_command(0 + 7, {}), std::invalid_argument);
}

// A removed avatar is no obstacle any more and cannot be moved.
TEST(Avatars, RemovedAvatarIsNoObstacle) {
  const Vec2 spot(10.0, 0.02);
  Simulation sim(single_file(), {walking_mind()}, std::make_shared<ship::StillWater>(), config(0.2));
  const auto id = sim.add_avatar(avatar_at(spot));
  sim.remove_avatar(id);
  EXPECT_FALSE(sim.is_present_avatar(id));
  EXPECT_EQ(sim.crowd().status[sim.slot_of(id)], AgentStatus::Removed);
  EXPECT_LT(closest_approach(sim, spot, id), 0.1);
  EXPECT_THROW(sim.remove_avatar(id), std::invalid_argument);
}

// Avatars joining mid-run survive the reordering of slots for locality, and the same joins at the
// same ticks give bit-identical states.
TEST(Avatars, JoinsMidRunAreDeterministicThroughReordering) {
  auto run = [] {
    SimulationConfig cfg = config(0.2);
    cfg.reorder_interval = 7;
    cfg.reorder_min_agents = 1;
    Crowd c;
    SplitMix64 rng(5);
    for (int i = 0; i < 60; ++i) {
      AgentSpec a;
      a.position = Vec2(rng.uniform(0, 10), rng.uniform(0, 10));
      a.goal = Vec2(30, 5);
      a.seed = rng.next();
      c.add(a);
    }
    Simulation sim(std::move(c), {walking_mind()}, std::make_shared<ship::StillWater>(), cfg);
    std::vector<std::uint32_t> avatars;
    for (int k = 0; k < 200; ++k) {
      if (k == 13 || k == 50) {
        avatars.push_back(sim.add_avatar(avatar_at(Vec2(15.0, 3.0 + static_cast<double>(avatars.size())))));
        sim.set_avatar_command(avatars.back(), {AvatarCommand::Mode::Velocity, Vec2(-0.5, 0.1)});
      }
      sim.step();
    }
    std::vector<double> state;
    for (std::uint32_t id = 0; id < sim.crowd().size(); ++id) {
      const std::size_t i = sim.slot_of(id);
      EXPECT_EQ(sim.crowd().id[i], id);
      state.push_back(sim.crowd().position[i].x());
      state.push_back(sim.crowd().position[i].y());
    }
    EXPECT_EQ(avatars, (std::vector<std::uint32_t>{60, 61}));
    return state;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), 124u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

// A departed avatar's id and slot go to the next avatar added config.avatar_reuse_after (10 s)
// after it left, not before: the crowd does not grow with every join of a long session. The
// newcomer starts afresh where it is placed, and the same joins and leaves give the same ids and
// states (replays and resumes stay bit-identical).
TEST(Avatars, DepartedAvatarsSlotIsReusedAfterTheDelay) {
  auto run = [] {
    SimulationConfig cfg = config(0.2);
    cfg.reorder_interval = 7;
    cfg.reorder_min_agents = 1;
    Simulation sim(single_file(), {walking_mind()}, std::make_shared<ship::StillWater>(), cfg);
    const auto first = sim.add_avatar(avatar_at(Vec2(12.0, 3.0)));
    const auto second = sim.add_avatar(avatar_at(Vec2(12.0, -3.0)));
    sim.set_avatar_command(first, {AvatarCommand::Mode::Velocity, Vec2(0.5, 0.0)});
    for (int k = 0; k < 20; ++k) sim.step();
    sim.remove_avatar(second);
    sim.remove_avatar(first);
    const std::uint64_t left = sim.tick();
    const auto wait = static_cast<std::uint64_t>(std::llround(10.0 / cfg.dt));
    while (sim.tick() < left + wait - 1) sim.step();
    EXPECT_FALSE(sim.has_reusable_avatar_slot());
    const auto early = sim.add_avatar(avatar_at(Vec2(14.0, 3.0)));  // 9.95 s after: a new slot
    EXPECT_EQ(early, 7u);
    sim.step();
    EXPECT_TRUE(sim.has_reusable_avatar_slot());
    const auto reused = sim.add_avatar(avatar_at(Vec2(16.0, 2.0)));
    EXPECT_EQ(reused, first);  // both left at one tick: the lower id first
    const std::size_t i = sim.slot_of(reused);
    EXPECT_EQ(sim.crowd().id[i], reused);
    EXPECT_TRUE(sim.is_present_avatar(reused));
    EXPECT_FALSE(sim.removed_at(reused).has_value());
    EXPECT_EQ(sim.crowd().status[i], AgentStatus::Moving);
    EXPECT_EQ(sim.crowd().position[i], Vec2(16.0, 2.0));
    EXPECT_EQ(sim.crowd().velocity[i], Vec2::Zero());
    EXPECT_EQ(sim.crowd().size(), 8u);
    EXPECT_EQ(sim.avatar_slots(), 3u);
    EXPECT_EQ(sim.scene_agents(), 5u);
    EXPECT_EQ(sim.add_avatar(avatar_at(Vec2(16.0, -2.0))), second);
    EXPECT_FALSE(sim.has_reusable_avatar_slot());
    EXPECT_EQ(sim.crowd().size(), 8u);
    sim.set_avatar_command(reused, {AvatarCommand::Mode::Target, Vec2(18.0, 2.0)});
    for (int k = 0; k < 100; ++k) sim.step();
    EXPECT_NEAR(sim.crowd().position[sim.slot_of(reused)].x(), 18.0, 0.3);
    std::vector<double> state;
    for (std::uint32_t id = 0; id < sim.crowd().size(); ++id) {
      state.push_back(sim.crowd().position[sim.slot_of(id)].x());
      state.push_back(sim.crowd().position[sim.slot_of(id)].y());
    }
    return state;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), 16u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

// avatar_reuse_after < 0: every avatar gets a new slot.
TEST(Avatars, NegativeReuseDelayNeverReuses) {
  SimulationConfig cfg = config();
  cfg.avatar_reuse_after = -1.0;
  Simulation sim(single_file(), {walking_mind()}, std::make_shared<ship::StillWater>(), cfg);
  sim.remove_avatar(sim.add_avatar(avatar_at(Vec2(12.0, 3.0))));
  for (int k = 0; k < 400; ++k) sim.step();
  EXPECT_FALSE(sim.has_reusable_avatar_slot());
  EXPECT_EQ(sim.add_avatar(avatar_at(Vec2(12.0, 3.0))), 6u);
}

// Bodies do not overlap in a crowd converging on one point either: without body exclusion the
// soft Separation lets centres come within 0.18 m; with 0.2 m bodies the closest two centres
// stay near 0.4 m (a residual is left where several press at once).
TEST(Avatars, BodiesKeepApartInAConvergingCrowd) {
  auto closest = [](double body_radius) {
    Crowd c;
    SplitMix64 rng(9);
    for (int i = 0; i < 80; ++i) {
      AgentSpec a;
      a.position = Vec2(rng.uniform(0, 12), rng.uniform(0, 12));
      a.goal = Vec2(6, 6);
      a.seed = rng.next();
      c.add(a);
    }
    Mind m = walking_mind();
    m.arrival_radius = 0.01;  // nobody arrives: they all press on the goal
    Simulation sim(std::move(c), {m}, std::make_shared<ship::StillWater>(), config(body_radius));
    double d_min = 1e9;
    for (int k = 0; k < 400; ++k) {
      sim.step();
      // They start where they were placed, overlapping some: a push is at most a walking speed,
      // so the first second sorts that out.
      if (sim.time() < 1.0) continue;
      const Crowd& cr = sim.crowd();
      for (std::size_t i = 0; i < cr.size(); ++i)
        for (std::size_t j = i + 1; j < cr.size(); ++j)
          if (cr.status[i] != AgentStatus::Arrived && cr.status[j] != AgentStatus::Arrived)  // arrived: gone
            d_min = std::min(d_min, (cr.position[i] - cr.position[j]).norm());
    }
    return d_min;
  };
  EXPECT_LT(closest(0.0), 0.25);
  EXPECT_GT(closest(0.2), 0.36);  // 0.38 with 3 passes (0.33 with 1)
}
