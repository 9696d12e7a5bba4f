// The timeline: states between samples, and the changes between them.
#include <map>

#include <gtest/gtest.h>

#include "render/timeline/Capture.hpp"
#include "render/timeline/SessionEvents.hpp"
#include "render/timeline/Timeline.hpp"
#include "tests/support/RenderScene.hpp"

using namespace velos;
using namespace velos::render;

namespace {

Sample sample(double t, float x, std::uint8_t status, double roll = 0.0) {
  Sample s;
  s.t = t;
  s.agents = {{0, 1, x, 0.0f, 1.0f, 0.0f, status, false}, {1, 1, 2.0f, 1.0f, 0.0f, 0.0f, sample_status::kWaiting, false}};
  ShipSample ship;
  ship.rotation = Vec3(roll, 0, 0);
  s.ship = ship;
  return s;
}

class TimelineTest : public ::testing::Test {
 protected:
  scene::Scene scene_ = scene::load_scene(test::write_render_scene("timeline"));
};

TEST_F(TimelineTest, InterpolatesPositionsAndShipBetweenSamples) {
  Timeline tl(scene_);
  tl.add(sample(0.0, 1.0f, sample_status::kMoving, 0.0));
  tl.add(sample(0.5, 1.5f, sample_status::kMoving, 0.1));
  const ViewState v = tl.at(0.2);
  ASSERT_EQ(v.bodies.size(), 2u);
  EXPECT_NEAR(v.bodies[0].at.x(), 1.2, 1e-6);
  EXPECT_NEAR(v.ship_rotation.x(), 0.04, 1e-12);
  EXPECT_NEAR(v.bodies[0].heading, 0.0, 1e-12);
  EXPECT_EQ(v.hud.total, 2u);
  EXPECT_NEAR(tl.at(-3.0).bodies[0].at.x(), 1.0, 1e-6) << "clamped to the first sample";
  EXPECT_NEAR(tl.at(9.0).bodies[0].at.x(), 1.5, 1e-6) << "and to the last";
}

TEST_F(TimelineTest, TheNearerSampleSaysWhatAnAgentDoes) {
  Timeline tl(scene_);
  tl.add(sample(0.0, 1.0f, sample_status::kMoving));
  tl.add(sample(0.5, 1.0f, sample_status::kInterrupted));
  tl.add(sample(1.0, 1.0f, sample_status::kArrived));
  EXPECT_EQ(tl.at(0.2).bodies[0].look, BodyLook::Moving);
  EXPECT_EQ(tl.at(0.3).bodies[0].look, BodyLook::Interrupted);
  EXPECT_EQ(tl.at(0.3).bodies[1].look, BodyLook::Waiting);
  EXPECT_EQ(tl.at(1.0).hud.arrived, 1u);
}

TEST_F(TimelineTest, DoorsAreasNamesAndInterruptionsChangeAtTheirTime) {
  Timeline tl(scene_);
  tl.add(sample(0.0, 1.0f, sample_status::kMoving));
  tl.add(sample(10.0, 1.0f, sample_status::kMoving));
  tl.door(2.0, "d1", true);
  tl.door(2.0, "no-such-door", false);
  tl.mii(3.0);
  tl.mii(4.0);
  tl.block(5.0, {1, Vec2(0, 0), Vec2(1, 1)}, "a", true);
  tl.block(6.0, {}, "a", false);
  tl.name(1.0, 1, "ana");
  EXPECT_FALSE(tl.at(1.9).doors_open[0]) << "closed in the scene";
  EXPECT_TRUE(tl.at(2.0).doors_open[0]);
  EXPECT_EQ(tl.at(3.5).hud.miis, 1u);
  EXPECT_EQ(tl.at(4.0).hud.miis, 2u);
  EXPECT_EQ(tl.at(5.5).blocked.size(), 1u);
  EXPECT_EQ(tl.at(6.5).blocked.size(), 0u);
  ASSERT_EQ(tl.at(1.0).labels.size(), 1u);
  EXPECT_EQ(tl.at(1.0).labels[0].text, "ana");
  tl.reset(7.0);
  EXPECT_FALSE(tl.at(7.5).doors_open[0]) << "a reset starts from the scene again";
  EXPECT_EQ(tl.at(7.5).hud.miis, 0u);
  EXPECT_TRUE(tl.at(7.5).labels.empty());
}

// A hazard zone is drawn as a door: a session's hazard_changed closes it while it is impassable.
TEST_F(TimelineTest, AHazardChangeClosesItsZoneWhileImpassable) {
  Timeline tl(scene_);
  tl.add(sample(0.0, 1.0f, sample_status::kMoving));
  tl.add(sample(10.0, 1.0f, sample_status::kMoving));
  tl.door(0.5, "d1", true);
  Event e;
  e.kind(EventKind::EVENT_HAZARD_CHANGED);
  e.subject("d1");
  e.detail("impassable (time table)");
  EXPECT_TRUE(apply_event(tl, e, 3.0));
  e.detail("slowed, visibility 2 m");
  EXPECT_TRUE(apply_event(tl, e, 6.0));
  EXPECT_TRUE(tl.at(2.9).doors_open[0]);
  EXPECT_FALSE(tl.at(3.0).doors_open[0]);
  EXPECT_TRUE(tl.at(6.0).doors_open[0]) << "slowed is passable";
}

TEST_F(TimelineTest, RemovedAgentsAreNotDrawnAndRepeatedSamplesIgnored) {
  Timeline tl(scene_);
  tl.add(sample(0.0, 1.0f, sample_status::kRemoved));
  tl.add(sample(0.0, 5.0f, sample_status::kMoving));
  EXPECT_EQ(tl.samples(), 1u);
  EXPECT_EQ(tl.at(0.0).bodies.size(), 1u);
}

TEST_F(TimelineTest, AnAgentListedTwiceIsOnePerson) {
  Timeline tl(scene_);
  Sample s = sample(0.0, 1.0f, sample_status::kArrived);
  s.agents.push_back(s.agents[0]);
  tl.add(s);
  const ViewState v = tl.at(0.0);
  EXPECT_EQ(v.bodies.size(), 2u);
  EXPECT_EQ(v.hud.arrived, 1u);
  EXPECT_EQ(v.hud.total, 2u);
}

TEST_F(TimelineTest, AvatarsKeepTheirNamesAcrossAReset) {
  // Run 1: avatars 10 (ana) and 11 (kostas) after the crowd. The reset respawns them, in that
  // order, after the new run's crowd: 2 and 3 here.
  auto with_avatars = [](double t, std::vector<std::uint32_t> ids) {
    Sample s;
    s.t = t;
    s.agents.push_back({0, 1, 1.0f, 0.0f, 0.0f, 0.0f, sample_status::kMoving, false});
    for (auto id : ids) s.agents.push_back({id, 1, 2.0f, 0.0f, 0.0f, 0.0f, sample_status::kMoving, true});
    return s;
  };
  Timeline tl(scene_);
  tl.add(with_avatars(0.0, {10, 11}));
  tl.add(with_avatars(5.0, {2, 3}));
  tl.name(0.0, 10, "ana");
  tl.name(0.0, 11, "kostas");
  tl.reset(5.0);
  tl.name(6.0, 4, "eleni");  // joined after the reset
  tl.add(with_avatars(7.0, {2, 3, 4}));
  const auto names = [&](double t) {
    std::map<std::uint32_t, std::string> m;
    for (const auto& l : tl.at(t).labels) m[l.agent] = l.text;
    return m;
  };
  EXPECT_EQ(names(1.0), (std::map<std::uint32_t, std::string>{{10, "ana"}, {11, "kostas"}}));
  EXPECT_EQ(names(5.0), (std::map<std::uint32_t, std::string>{{2, "ana"}, {3, "kostas"}}));
  EXPECT_EQ(names(7.0), (std::map<std::uint32_t, std::string>{{2, "ana"}, {3, "kostas"}, {4, "eleni"}}));
}

TEST(FramePlanTest, FramesAreStepsOfSimTime) {
  FramePlan p;
  p.fps = 10;
  EXPECT_EQ(frame_count(p, 0.0, 55.3), 554u);
  EXPECT_EQ(frame_count(p, 0.0, 0.0), 1u);
  EXPECT_EQ(frame_count(p, 1.0, 0.5), 0u);
  p.speed = 2;
  EXPECT_EQ(frame_count(p, 0.0, 10.0), 51u);
  EXPECT_DOUBLE_EQ(frame_time(p, 1.0, 5), 2.0);
  EXPECT_THROW(frame_count(p, 0.0, 1e12), std::invalid_argument) << "a span beyond any video";
}

}  // namespace
