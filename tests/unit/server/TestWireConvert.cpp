#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/crowd/Simulation.hpp"
#include "common/ship/MotionSource.hpp"
#include "server/dds/WireConvert.hpp"

using namespace velos;

// The frame carries every agent with its position, velocity and status as the core has them.
TEST(WireConvert, FrameCarriesEveryAgent) {
  crowd::Crowd c;
  for (int i = 0; i < 3; ++i) {
    crowd::AgentSpec a;
    a.position = Vec2(i, 2.0 * i);
    a.goal = Vec2(20, 0);
    a.deck = 5;
    c.add(a);
  }
  crowd::Mind m;
  m.behaviours = {{crowd::BehaviourKind::Seek, 1.0, {}}};
  crowd::SimulationConfig cfg;
  cfg.dt = 0.1;
  crowd::Simulation sim(std::move(c), {m}, std::make_shared<ship::StillWater>(), cfg);
  sim.step();
  std::vector<AgentFrame> chunks;
  server::to_wire(sim, 77, chunks);
  ASSERT_EQ(chunks.size(), 1u);
  const AgentFrame& f = chunks[0];
  EXPECT_EQ(f.stamp_ns(), 77u);
  EXPECT_EQ(f.total(), 3u);
  EXPECT_EQ(f.tick(), 1u);
  EXPECT_DOUBLE_EQ(f.sim_time(), 0.1);
  ASSERT_EQ(f.agents().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(f.agents()[i].id(), i);
    EXPECT_EQ(f.agents()[i].deck(), 5);
    EXPECT_FLOAT_EQ(f.agents()[i].x(), static_cast<float>(sim.crowd().position[i].x()));
    EXPECT_FLOAT_EQ(f.agents()[i].vy(), static_cast<float>(sim.crowd().velocity[i].y()));
    EXPECT_EQ(f.agents()[i].status(), static_cast<uint8_t>(crowd::AgentStatus::Moving));
  }
}

// A large crowd's tick is split into chunks under the 64 KB that best-effort samples must stay
// below; together they carry every agent once, in id order, each chunk knowing the whole.
TEST(WireConvert, LargeCrowdIsSplitIntoChunksUnder64KB) {
  crowd::Crowd c;
  for (int i = 0; i < 4500; ++i) {
    crowd::AgentSpec a;
    a.position = Vec2(0.01 * i, 0.0);
    a.goal = Vec2(100, 0);
    c.add(a);
  }
  crowd::Mind m;
  m.behaviours = {{crowd::BehaviourKind::Seek, 1.0, {}}};
  crowd::Simulation sim(std::move(c), {m}, std::make_shared<ship::StillWater>(), {});
  std::vector<AgentFrame> chunks;
  server::to_wire(sim, 1, chunks);
  ASSERT_EQ(chunks.size(), 3u);
  std::uint32_t next = 0;
  AgentFramePubSubType type;
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    EXPECT_EQ(chunks[k].chunk(), k);
    EXPECT_EQ(chunks[k].chunks(), 3u);
    EXPECT_EQ(chunks[k].first(), next);
    EXPECT_EQ(chunks[k].total(), 4500u);
    for (const auto& a : chunks[k].agents()) EXPECT_EQ(a.id(), next++);
    AgentFrame copy = chunks[k];
    EXPECT_LT(type.getSerializedSizeProvider(&copy)(), 64u * 1024u);
  }
  EXPECT_EQ(next, 4500u);
}

// An avatar that left is sent with status removed for kRemovedAvatarShown of simulated time, then
// not at all: frames do not grow with every join of a long session. The others keep their ids.
TEST(WireConvert, ADepartedAvatarIsSentAWhileThenNoMore) {
  crowd::Crowd c;
  crowd::AgentSpec a;
  a.position = Vec2(0, 0);
  a.goal = Vec2(20, 0);
  c.add(a);
  crowd::Mind m;
  m.behaviours = {{crowd::BehaviourKind::Seek, 1.0, {}}};
  crowd::SimulationConfig cfg;
  cfg.dt = 0.1;
  crowd::Simulation sim(std::move(c), {m}, std::make_shared<ship::StillWater>(), cfg);
  crowd::AgentSpec first, second;
  first.position = Vec2(5, 0);
  second.position = Vec2(5, 3);
  const std::uint32_t gone = sim.add_avatar(first), stays = sim.add_avatar(second);
  sim.step();
  sim.remove_avatar(gone);
  const std::uint64_t left_at = sim.tick();
  std::vector<AgentFrame> chunks;
  const auto shown_ticks = static_cast<std::uint64_t>(std::ceil(server::kRemovedAvatarShown / cfg.dt));
  while (sim.tick() < left_at + shown_ticks) {
    server::to_wire(sim, 0, chunks);
    ASSERT_EQ(chunks[0].agents().size(), 3u) << "at tick " << sim.tick();
    EXPECT_EQ(chunks[0].agents()[gone].status(), transport::agent_status::kRemoved);
    sim.step();
  }
  server::to_wire(sim, 0, chunks);
  ASSERT_EQ(chunks[0].total(), 2u);
  ASSERT_EQ(chunks[0].agents().size(), 2u);
  EXPECT_EQ(chunks[0].agents()[0].id(), 0u);
  EXPECT_EQ(chunks[0].agents()[1].id(), stays);
  EXPECT_EQ(server::ids_on_the_wire(sim), (std::vector<std::uint32_t>{0u, stays}));
}
