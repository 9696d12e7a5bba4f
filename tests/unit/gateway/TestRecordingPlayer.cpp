// A recording as the page replays it: one timeline over the runs a reset starts, the frame at any
// time of it, and the events passed on the way.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server/gateway/RecordingPlayer.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "tests/support/TempFiles.hpp"

using namespace velos;
using velos::gateway::RecordingPlayer;

namespace {

constexpr double kDt = 0.05;

AgentFrame frame_at(std::uint64_t tick, float x) {
  AgentFrame f;
  f.tick(tick);
  f.sim_time(static_cast<double>(tick) * kDt);
  AgentState a;
  a.id(0);
  a.deck(5);
  a.x(x);
  a.status(2);
  f.agents().push_back(a);
  return f;
}

Event event(std::uint64_t seq, std::uint64_t tick, EventKind kind, const std::string& subject = {}) {
  Event e;
  e.seq(seq);
  e.tick(tick);
  e.sim_time(static_cast<double>(tick) * kDt);
  e.kind(kind);
  e.subject(subject);
  return e;
}

std::string kind_of(const std::string& message) { return nlohmann::json::parse(message)["kind"]; }

/// Run 0: ticks 0..10, the door opened at tick 5, then a reset; run 1: ticks 0..6, opened again at 2.
std::filesystem::path two_runs() {
  const auto file = velos::test::temp_file("replay", "two-runs", "", ".sqlite");
  server::SessionWriter w(file, {{"scene_file", "/nowhere/scene.yaml"}, {"scene", "s"}, {"case", ""}, {"seed", "1"}, {"dt", "0.05"}});
  for (std::uint64_t t = 0; t <= 10; ++t) w.frame(0, {frame_at(t, static_cast<float>(t))});
  for (std::uint64_t t = 0; t <= 6; ++t) w.frame(1, {frame_at(t, 100.0f + static_cast<float>(t))});
  w.events({event(1, 5, EventKind::EVENT_DOOR_OPENED, "D3"), event(2, 0, EventKind::EVENT_RESET),
            event(3, 2, EventKind::EVENT_DOOR_OPENED, "D3")});
  w.close();
  return file;
}

}  // namespace

TEST(RecordingPlayer, RunsFollowEachOtherOnOneTimeline) {
  const RecordingPlayer p(two_runs());
  ASSERT_EQ(p.frames(), 18u);
  // Run 1 starts one tick after run 0's last frame (0.5 s): at 0.55 s; it ends 0.3 s later.
  EXPECT_NEAR(p.duration(), 0.85, 1e-9);
  EXPECT_EQ(p.index_at(-1.0), 0u);
  EXPECT_EQ(p.index_at(0.26), 5u);
  EXPECT_NEAR(p.frame(p.index_at(0.52)).agents[0].x(), 10.0f, 1e-6) << "between the runs: the last of run 0";
  EXPECT_NEAR(p.frame(p.index_at(0.55)).agents[0].x(), 100.0f, 1e-6);
  EXPECT_NEAR(p.frame(p.index_at(10.0)).agents[0].x(), 106.0f, 1e-6);
  EXPECT_NEAR(p.time_of(p.index_at(0.7)), 0.7, 1e-9);
}

TEST(RecordingPlayer, EventsComeWhereTheyHappenedOnTheTimeline) {
  const RecordingPlayer p(two_runs());
  EXPECT_TRUE(p.events_between(-1.0, 0.2).empty());
  const auto first = p.events_between(0.2, 0.25);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(kind_of(first[0]), "door_opened");
  // The reset opens run 1 (at its time 0); the second opening is 0.1 s into it.
  const auto second = p.events_between(0.25, 0.6);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(kind_of(second[0]), "reset");
  const auto third = p.events_between(0.6, 0.65);
  ASSERT_EQ(third.size(), 1u);
  EXPECT_EQ(kind_of(third[0]), "door_opened");
  EXPECT_EQ(p.events_between(-1.0, 10.0).size(), 3u);
}

TEST(RecordingPlayer, WhatIsNotARecordingIsSaidSo) {
  const auto junk = velos::test::temp_file("replay", "junk", "not sqlite at all", ".sqlite");
  EXPECT_THROW(RecordingPlayer{junk}, std::runtime_error);
}
