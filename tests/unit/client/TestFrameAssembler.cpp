#include <gtest/gtest.h>

#include "client/session/FrameAssembler.hpp"

// A tick's chunks become one whole frame whatever order they come in; a tick with a lost chunk is
// never shown and is counted as missed; chunks that contradict their tick are dropped.

using namespace velos;

namespace {

AgentFrame chunk(std::uint64_t tick, std::uint16_t k, std::uint16_t chunks, std::uint32_t per, std::uint32_t total) {
  AgentFrame f;
  f.tick(tick);
  f.sim_time(0.05 * static_cast<double>(tick));
  f.chunk(k);
  f.chunks(chunks);
  f.first(k * per);
  f.total(total);
  const std::uint32_t n = std::min(per, total - k * per);
  f.agents().resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    f.agents()[i].id(k * per + i);
    f.agents()[i].x(static_cast<float>(tick));
  }
  return f;
}

}  // namespace

TEST(FrameAssembler, WholeTickFromChunksInAnyOrder) {
  client::FrameAssembler a;
  EXPECT_FALSE(a.add(chunk(7, 2, 3, 4, 10)));
  EXPECT_FALSE(a.add(chunk(7, 0, 3, 4, 10)));
  EXPECT_FALSE(a.add(chunk(7, 0, 3, 4, 10)));  // a duplicate changes nothing
  EXPECT_FALSE(a.frame().has_value());
  EXPECT_TRUE(a.add(chunk(7, 1, 3, 4, 10)));
  ASSERT_TRUE(a.frame().has_value());
  EXPECT_EQ(a.frame()->tick, 7u);
  ASSERT_EQ(a.frame()->agents.size(), 10u);
  for (std::uint32_t i = 0; i < 10; ++i) EXPECT_EQ(a.frame()->agents[i].id(), i);
  EXPECT_FALSE(a.add(chunk(7, 1, 3, 4, 10)));  // a late copy of a whole tick
  EXPECT_EQ(a.completed(), 1u);
  EXPECT_EQ(a.missed(), 0u);
}

TEST(FrameAssembler, LostChunkMeansAMissedTick) {
  client::FrameAssembler a;
  ASSERT_TRUE(a.add(chunk(1, 0, 2, 5, 10)) == false);
  ASSERT_TRUE(a.add(chunk(1, 1, 2, 5, 10)));
  a.add(chunk(2, 0, 2, 5, 10));  // tick 2's second chunk is lost
  EXPECT_FALSE(a.add(chunk(3, 1, 2, 5, 10)));
  EXPECT_TRUE(a.add(chunk(3, 0, 2, 5, 10)));
  EXPECT_EQ(a.frame()->tick, 3u);
  EXPECT_EQ(a.missed(), 1u);
  EXPECT_EQ(a.completed(), 2u);
  // After a reset of the session its ticks start again: an older tick is a new one, not stale.
  EXPECT_TRUE(a.add(chunk(0, 0, 1, 5, 5)));
  EXPECT_EQ(a.frame()->tick, 0u);
}

TEST(FrameAssembler, ContradictoryChunksAreDropped) {
  client::FrameAssembler a;
  AgentFrame bad = chunk(1, 0, 2, 5, 10);
  bad.total(3);  // five agents in a tick of three
  EXPECT_FALSE(a.add(bad));
  AgentFrame none = chunk(1, 0, 1, 5, 5);
  none.chunks(0);
  EXPECT_FALSE(a.add(none));
  a.add(chunk(4, 0, 2, 5, 10));
  EXPECT_FALSE(a.add(chunk(4, 1, 3, 5, 10)));  // the tick had two chunks, not three
  AgentFrame huge = chunk(5, 0, 1, 5, 5);
  huge.total(0xFFFFFFFFu);  // no allocation of 4 G agents for what a publisher claims
  EXPECT_FALSE(a.add(huge));
  AgentFrame many = chunk(5, 0, 1, 5, 5);
  many.chunks(1000);  // more chunks than a tick can have
  EXPECT_FALSE(a.add(many));
  EXPECT_EQ(a.malformed(), 5u);
  EXPECT_FALSE(a.frame().has_value());
}

// A reliable reader that fell behind gets its backlog key by key (all of chunk 0's ticks, then
// chunk 1's): every tick still comes out whole, in order, none missed.
TEST(FrameAssembler, BacklogKeyByKeyGivesEveryTickInOrder) {
  client::FrameAssembler a;
  std::vector<std::uint64_t> whole;
  for (std::uint16_t k = 0; k < 3; ++k)
    for (std::uint64_t tick = 1; tick <= 5; ++tick)
      if (a.add(chunk(tick, k, 3, 4, 10))) whole.push_back(a.frame()->tick);
  EXPECT_EQ(whole, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(a.missed(), 0u);
}
