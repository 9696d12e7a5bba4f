#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "common/scene/SceneLoader.hpp"
#include "server/session/RecordedRun.hpp"
#include "server/session/SessionHost.hpp"

// The session host without its transport: inputs applied between ticks, as the server and a
// replay apply them. On the shipped session scene (the real Deck 5 mesh).

using namespace velos;
using namespace velos::server;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";

SessionHost host(const std::string& case_name = "", bool wait_start = false) {
  HostOptions o;
  o.seed = 3;
  o.wait_start = wait_start;
  return SessionHost(scene::load_scene(kScene, case_name), o);
}

Join join(const std::string& client, Role role) {
  Join j;
  j.client(client);
  j.name(client);
  j.role(role);
  return j;
}

SessionControl control(std::uint32_t who, ControlKind kind, std::uint64_t count = 0, double a = 0, double b = 0) {
  SessionControl c;
  c.participant(who);
  c.kind(kind);
  c.count(count);
  c.a(a);
  c.b(b);
  return c;
}

CrewAction crew(std::uint32_t who, CrewActionKind kind, const std::string& name, double x = 0, double y = 0) {
  CrewAction c;
  c.participant(who);
  c.kind(kind);
  c.name(name);
  c.x0(x);
  c.y0(y);
  c.deck(-1);
  return c;
}

std::vector<Event> of_kind(const std::vector<Event>& events, EventKind k) {
  std::vector<Event> out;
  for (const auto& e : events)
    if (e.kind() == k) out.push_back(e);
  return out;
}

std::vector<double> positions(const crowd::Simulation& sim) {
  std::vector<double> out;
  for (std::uint32_t id = 0; id < sim.crowd().size(); ++id) {
    out.push_back(sim.crowd().position[sim.slot_of(id)].x());
    out.push_back(sim.crowd().position[sim.slot_of(id)].y());
  }
  return out;
}

}  // namespace

// Joins get ids in order; everyone but an observer gets an avatar in the crowd; a second join of
// one client, an unknown role and an over-long key are rejected with a reason.
TEST(SessionHost, JoinsAndTheirRejections) {
  SessionHost h = host();
  h.apply(join("a", Role::ROLE_DESIGNER));
  h.apply(join("b", Role::ROLE_OBSERVER));
  h.apply(join("a", Role::ROLE_CREW));
  Join bad = join("c", Role::ROLE_CREW);
  bad.role(static_cast<Role>(42));
  h.apply(bad);
  h.apply(join(std::string(200, 'x'), Role::ROLE_CREW));
  ASSERT_EQ(h.participants().size(), 2u);
  EXPECT_EQ(h.participants()[0].id(), 1u);
  EXPECT_EQ(h.participants()[0].avatar(), 16);  // after the 16 passengers
  EXPECT_EQ(h.participants()[1].avatar(), -1);
  EXPECT_EQ(h.sim().crowd().size(), 17u);
  const auto events = h.take_events();
  EXPECT_EQ(of_kind(events, EventKind::EVENT_JOINED).size(), 2u);
  const auto rejected = of_kind(events, EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].detail().find("already joined as participant 1"), std::string::npos);
  EXPECT_NE(rejected[1].detail().find("unknown role 42"), std::string::npos);
  EXPECT_NE(rejected[2].detail().find("1 to 128 characters"), std::string::npos);
  EXPECT_EQ(h.session_info().participants().size(), 2u);
}

// A long session of many short visits: a departed avatar's slot goes to a later joiner once it
// has been gone avatar_reuse_after (10 s), so the crowd stays bounded; 256 slots held at once
// (all joined and left within 10 s) refuse the next join with a reason, and it gets in later.
TEST(SessionHost, ShortVisitsReuseAvatarSlots) {
  SessionHost h = host();
  auto visit = [&h](const std::string& client) {
    h.apply(join(client, Role::ROLE_PASSENGER));
    const auto& ps = h.participants();
    const auto it = std::find_if(ps.begin(), ps.end(), [&](const ParticipantInfo& p) { return p.client() == client; });
    if (it == ps.end()) return -1;
    const std::int32_t avatar = it->avatar();
    Leave l;
    l.client(client);
    l.participant(it->id());
    h.apply(l);
    return avatar;
  };
  for (int k = 0; k < 256; ++k) EXPECT_EQ(visit("v" + std::to_string(k)), 16 + k);
  (void)h.take_events();
  EXPECT_EQ(visit("late"), -1);
  const auto rejected = of_kind(h.take_events(), EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 1u);
  EXPECT_NE(rejected[0].detail().find("256 avatars are in this run or left it in the last 10 s"), std::string::npos);
  for (int k = 0; k < 200; ++k) h.step();
  EXPECT_EQ(visit("late"), 16);
  // 1,000 more visits, one a tick: the crowd never grows past the scene and 256 avatar slots.
  for (int k = 0; k < 1000; ++k) {
    EXPECT_GE(visit("w" + std::to_string(k)), 16);
    h.step();
  }
  EXPECT_EQ(h.sim().crowd().size(), 16u + 256u);
  EXPECT_TRUE(of_kind(h.take_events(), EventKind::EVENT_REJECTED).empty());
}

std::uint32_t id_of(const SessionHost& h, const std::string& client) {
  for (const auto& p : h.participants())
    if (p.client() == client) return p.id();
  return 0;
}

void leave(SessionHost& h, const std::string& client) {
  Leave l;
  l.client(client);
  l.participant(id_of(h, client));
  h.apply(l);
}

// A departed participant's id goes to a newcomer kParticipantReuseAfter (10 s) after it left, the
// lowest first, or at once after a reset; the participants stay listed in id order. So a session's
// ids (the keys of its input readers) stay as few as the participants present at once.
TEST(SessionHost, ParticipantIdsAreReusedAfterTheDelay) {
  SessionHost h = host();
  const double dt = h.sim().config().dt;
  const auto wait = static_cast<int>(std::ceil(kParticipantReuseAfter / dt - 1e-9));
  h.apply(join("d", Role::ROLE_DESIGNER));
  h.apply(join("a", Role::ROLE_PASSENGER));
  h.apply(join("b", Role::ROLE_OBSERVER));
  EXPECT_EQ(id_of(h, "a"), 2u);
  leave(h, "b");
  leave(h, "a");
  for (int k = 0; k < wait - 1; ++k) h.step();
  h.apply(join("c", Role::ROLE_PASSENGER));
  EXPECT_EQ(id_of(h, "c"), 4u);  // a tick too soon: a new id
  h.step();
  h.apply(join("e", Role::ROLE_PASSENGER));
  h.apply(join("f", Role::ROLE_PASSENGER));
  h.apply(join("g", Role::ROLE_PASSENGER));
  EXPECT_EQ(id_of(h, "e"), 2u);  // the lowest of those that left 10 s ago
  EXPECT_EQ(id_of(h, "f"), 3u);
  EXPECT_EQ(id_of(h, "g"), 5u);
  ASSERT_EQ(h.joined_at(2), (SessionTick{0, static_cast<std::uint64_t>(wait)}));
  EXPECT_FALSE(h.joined_at(9).has_value());
  std::vector<std::uint32_t> ids;
  for (const auto& p : h.participants()) ids.push_back(p.id());
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{1, 2, 3, 4, 5}));
  // The joined events carry the reused ids.
  std::vector<std::uint32_t> joined;
  for (const auto& e : of_kind(h.take_events(), EventKind::EVENT_JOINED)) joined.push_back(e.participant());
  EXPECT_EQ(joined, (std::vector<std::uint32_t>{1, 2, 3, 4, 2, 3, 5}));
  // After a reset, the ticks start again: who left before it may be replaced at once.
  leave(h, "g");
  h.apply(control(1, ControlKind::CONTROL_RESET, 7));
  h.apply(join("h", Role::ROLE_PASSENGER));
  EXPECT_EQ(id_of(h, "h"), 5u);
}

// Paused, the session does not step; STEP N then steps exactly N ticks; RESUME runs on; STOP ends
// it and later inputs are refused.
TEST(SessionHost, PauseStepResumeStop) {
  SessionHost h = host();
  h.apply(join("d", Role::ROLE_DESIGNER));
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(h.step());
  h.apply(control(1, ControlKind::CONTROL_PAUSE));
  EXPECT_FALSE(h.step());
  EXPECT_EQ(h.sim().tick(), 10u);
  h.apply(control(1, ControlKind::CONTROL_STEP, 7));
  while (h.step()) {
  }
  EXPECT_EQ(h.sim().tick(), 17u);
  h.apply(control(1, ControlKind::CONTROL_RESUME));
  EXPECT_TRUE(h.step());
  h.apply(control(1, ControlKind::CONTROL_STEP, 3));  // not while running
  h.apply(control(1, ControlKind::CONTROL_SPEED, 0, -2.0));
  h.apply(control(1, ControlKind::CONTROL_STOP));
  EXPECT_TRUE(h.finished());
  EXPECT_FALSE(h.step());
  h.apply(join("late", Role::ROLE_OBSERVER));
  const auto rejected = of_kind(h.take_events(), EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].detail().find("pause first"), std::string::npos);
  EXPECT_NE(rejected[1].detail().find("speed must be"), std::string::npos);
  EXPECT_NE(rejected[2].detail().find("finished"), std::string::npos);
}

// A crew member opens the closed door and group A, which had no route, gets one and walks out of
// its corridor into the lounge; a passenger may not open doors; unknown doors are refused.
TEST(SessionHost, CrewOpensTheDoorAndTheCorridorEmpties) {
  SessionHost h = host();
  h.apply(join("crew", Role::ROLE_CREW));
  h.apply(join("pax", Role::ROLE_PASSENGER));
  for (int k = 0; k < 100; ++k) h.step();
  auto max_x_of_group_a = [&] {
    double x = -1e9;
    for (std::uint32_t id = 0; id < 8; ++id) x = std::max(x, h.sim().crowd().position[h.sim().slot_of(id)].x());
    return x;
  };
  EXPECT_LT(max_x_of_group_a(), -6.4);
  h.apply(crew(2, CrewActionKind::CREW_OPEN_DOOR, "D3"));
  h.apply(crew(1, CrewActionKind::CREW_OPEN_DOOR, "D9"));
  h.apply(crew(1, CrewActionKind::CREW_OPEN_DOOR, "D3"));
  h.apply(crew(1, CrewActionKind::CREW_OPEN_DOOR, "D3"));
  const auto events = h.take_events();
  const auto rejected = of_kind(events, EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].detail().find("a passenger may not act as crew"), std::string::npos);
  EXPECT_NE(rejected[1].detail().find("no door 'D9'"), std::string::npos);
  EXPECT_NE(rejected[2].detail().find("already open"), std::string::npos);
  ASSERT_EQ(of_kind(events, EventKind::EVENT_DOOR_OPENED).size(), 1u);
  for (int k = 0; k < 400; ++k) h.step();  // 20 s
  EXPECT_GT(max_x_of_group_a(), -6.0);
}

// Guiding a group sends its people to a new target; an unknown group or a target off the deck is
// refused.
TEST(SessionHost, CrewGuidesAGroup) {
  SessionHost h = host();
  h.apply(join("crew", Role::ROLE_CREW));
  h.apply(crew(1, CrewActionKind::CREW_GUIDE_GROUP, "group-B", 0.0, -8.0));
  h.apply(crew(1, CrewActionKind::CREW_GUIDE_GROUP, "group-Z", 0.0, -8.0));
  h.apply(crew(1, CrewActionKind::CREW_GUIDE_GROUP, "group-B", -13.0, 0.0));  // inside the cabins
  const auto events = h.take_events();
  EXPECT_EQ(of_kind(events, EventKind::EVENT_GROUP_GUIDED).size(), 1u);
  EXPECT_EQ(of_kind(events, EventKind::EVENT_REJECTED).size(), 2u);
  for (std::uint32_t id = 8; id < 16; ++id) {
    const std::size_t i = h.sim().slot_of(id);
    EXPECT_EQ(h.sim().crowd().goal[i], Vec2(0.0, -8.0));
  }
  EXPECT_EQ(h.sim().crowd().goal[h.sim().slot_of(0)], Vec2(4.0, 0.0));  // group A: still to C
}

// A reset starts the run again from tick 0 with the new seed: the doors as the scene has them,
// the avatars of those present back at the spawn point.
TEST(SessionHost, ResetRestartsWithTheNewSeed) {
  SessionHost h = host();
  h.apply(join("d", Role::ROLE_DESIGNER));
  h.apply(crew(1, CrewActionKind::CREW_OPEN_DOOR, "D3"));
  for (int k = 0; k < 50; ++k) h.step();
  h.apply(control(1, ControlKind::CONTROL_RESET, 99));
  EXPECT_EQ(h.sim().tick(), 0u);
  EXPECT_EQ(h.seed(), 99u);
  EXPECT_EQ(h.resets(), 1u);
  EXPECT_EQ(h.sim().crowd().size(), 17u);
  EXPECT_EQ(h.participants()[0].avatar(), 16);
  // D3 is closed again: group A has no route.
  h.step();
  std::size_t no_route = 0;
  for (const auto& e : h.take_events()) no_route += e.kind() == EventKind::EVENT_NO_ROUTE;
  EXPECT_EQ(no_route, 8u);
  // And a fresh host with seed 99 and the same join computes the same state.
  HostOptions o;
  o.seed = 99;
  SessionHost fresh(scene::load_scene(kScene, ""), o);
  fresh.apply(join("d", Role::ROLE_DESIGNER));
  fresh.step();
  const auto a = positions(h.sim()), b = positions(fresh.sim());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

// "And in head seas?": a designer changes the heading live; the ship's motion changes from then on
// (beam seas roll the ship, head seas pitch it), and a still-water scene refuses.
TEST(SessionHost, SeaStateAndHeadingChangeLive) {
  SessionHost beam = host("beam-sea"), head = host("beam-sea");
  beam.apply(join("d", Role::ROLE_DESIGNER));
  head.apply(join("d", Role::ROLE_DESIGNER));
  head.apply(control(1, ControlKind::CONTROL_HEADING, 0, 180.0 * std::numbers::pi / 180.0));
  EXPECT_NEAR(head.session_info().heading(), std::numbers::pi, 1e-12);
  double roll_beam = 0, roll_head = 0, pitch_beam = 0, pitch_head = 0;
  for (int k = 0; k < 1200; ++k) {  // 60 s
    beam.step();
    head.step();
    roll_beam = std::max(roll_beam, std::abs(beam.sim().ship().rotation[0]));
    roll_head = std::max(roll_head, std::abs(head.sim().ship().rotation[0]));
    pitch_beam = std::max(pitch_beam, std::abs(beam.sim().ship().rotation[1]));
    pitch_head = std::max(pitch_head, std::abs(head.sim().ship().rotation[1]));
  }
  EXPECT_GT(roll_beam, 5.0 * roll_head + 1e-6);
  EXPECT_GT(pitch_head, 2.0 * pitch_beam + 1e-6);
  head.apply(control(1, ControlKind::CONTROL_SEA_STATE, 0, 2.0, 9.0));
  EXPECT_DOUBLE_EQ(head.session_info().hs(), 2.0);
  EXPECT_EQ(of_kind(head.take_events(), EventKind::EVENT_SEA_STATE_CHANGED).size(), 2u);

  SessionHost still = host();
  still.apply(join("d", Role::ROLE_DESIGNER));
  still.apply(control(1, ControlKind::CONTROL_SEA_STATE, 0, 2.0, 9.0));
  const auto rejected = of_kind(still.take_events(), EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 1u);
  EXPECT_NE(rejected[0].detail().find("ship_motion.source: rao"), std::string::npos);
}

// The same inputs at the same ticks give bit-identical states: what makes a replay exact.
TEST(SessionHost, SameInputsSameTicksSameState) {
  auto session = [] {
    SessionHost h = host();
    for (int k = 0; k < 300; ++k) {
      if (k == 5) h.apply(join("pax", Role::ROLE_PASSENGER));
      if (k == 6) {
        AvatarInput a;
        a.participant(1);
        a.avatar(16);
        a.mode(AvatarMode::AVATAR_TARGET);
        a.x(-1.0);
        a.y(2.2);
        h.apply(a);
      }
      if (k == 40) h.apply(join("crew", Role::ROLE_CREW));
      if (k == 100) h.apply(crew(2, CrewActionKind::CREW_OPEN_DOOR, "D3"));
      if (k == 200) h.time_out(1);
      h.step();
    }
    return positions(h.sim());
  };
  const auto a = session(), b = session();
  ASSERT_EQ(a.size(), 36u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

// Values a client may send that would stall or break the loop are refused: a speed that would make
// each tick sleep for hours, a heading that overflows, a deck that does not exist.
TEST(SessionHost, ValuesThatWouldStallOrBreakAreRefused) {
  SessionHost h = host("beam-sea");
  h.apply(join("d", Role::ROLE_DESIGNER));
  h.apply(control(1, ControlKind::CONTROL_SPEED, 0, 1e-6));
  h.apply(control(1, ControlKind::CONTROL_HEADING, 0, 1.7e308));
  CrewAction far = crew(1, CrewActionKind::CREW_GUIDE_GROUP, "group-A", 0.0, 0.0);
  far.deck(65541);  // deck 5 + 65536
  h.apply(far);
  const auto rejected = of_kind(h.take_events(), EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].detail().find("speed must be"), std::string::npos);
  EXPECT_NE(rejected[1].detail().find("finite angle"), std::string::npos);
  EXPECT_NE(rejected[2].detail().find("no deck 65541"), std::string::npos);
  h.apply(control(1, ControlKind::CONTROL_HEADING, 0, 2.0 * std::numbers::pi + 0.5));  // wraps to 0.5 rad
  EXPECT_NEAR(h.session_info().heading(), 0.5, 1e-9);
  for (int k = 0; k < 20; ++k) h.step();
  EXPECT_TRUE(h.sim().ship().rotation.allFinite());
}

// Inputs recorded after a reset in the same turn of the loop carry the new run's (run, tick):
// following a recording applies them too.
TEST(SessionHost, RecordedInputsAfterAResetInOneTurnAreApplied) {
  std::vector<RecordedInput> inputs(3);
  inputs[0] = {0, 0, "velos/join", 0, Input(join("d", Role::ROLE_DESIGNER))};
  inputs[1] = {0, 10, "velos/control", 1, Input(control(1, ControlKind::CONTROL_RESET, 5))};
  inputs[2] = {1, 0, "velos/join", 0, Input(join("late", Role::ROLE_PASSENGER))};
  SessionHost h = host();
  RecordedRunHooks hooks;
  hooks.at_tick = [](const SessionHost& s) { return s.resets() == 0 || s.sim().tick() < 20; };
  const std::string why = run_recorded_inputs(h, inputs, hooks);
  EXPECT_NE(why.find("stopped at tick 20"), std::string::npos) << why;
  EXPECT_EQ(h.resets(), 1u);
  ASSERT_EQ(h.participants().size(), 2u);
  EXPECT_EQ(h.participants()[1].name(), "late");
}

// A crew member blocks an area across the starboard corridor: group B, which walks it, has no
// route and stays behind it; unblocked, they get through. People inside an area cannot be blocked
// in, an area is blocked once, and only a blocked area can be unblocked.
TEST(SessionHost, CrewBlocksAndUnblocksAnArea) {
  SessionHost h = host();
  h.apply(join("crew", Role::ROLE_CREW));
  auto area = [&](CrewActionKind k, double x0, double y0, double x1, double y1) {
    CrewAction c = crew(1, k, "", x0, y0);
    c.x1(x1);
    c.y1(y1);
    return c;
  };
  h.apply(area(CrewActionKind::CREW_BLOCK_AREA, -9.0, -5.6, -8.4, -3.2));  // across the corridor, ahead of B
  h.apply(area(CrewActionKind::CREW_BLOCK_AREA, -9.0, -5.6, -8.4, -3.2));
  h.apply(area(CrewActionKind::CREW_BLOCK_AREA, -19.0, -6.0, -15.0, -3.0));  // where group B stands
  h.apply(area(CrewActionKind::CREW_UNBLOCK_AREA, 0.0, 0.0, 1.0, 1.0));
  auto events = h.take_events();
  ASSERT_EQ(of_kind(events, EventKind::EVENT_AREA_BLOCKED).size(), 1u);
  const auto rejected = of_kind(events, EventKind::EVENT_REJECTED);
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].detail().find("already blocked"), std::string::npos);
  EXPECT_NE(rejected[1].detail().find("people are inside"), std::string::npos);
  EXPECT_NE(rejected[2].detail().find("no blocked area"), std::string::npos);
  auto max_x_of_group_b = [&] {
    double x = -1e9;
    for (std::uint32_t id = 8; id < 16; ++id) x = std::max(x, h.sim().crowd().position[h.sim().slot_of(id)].x());
    return x;
  };
  for (int k = 0; k < 400; ++k) h.step();  // 20 s: long enough to have reached the lounge
  EXPECT_LT(max_x_of_group_b(), -9.0);
  h.apply(area(CrewActionKind::CREW_UNBLOCK_AREA, -8.4, -3.2, -9.0, -5.6));  // the corners in any order
  events = h.take_events();
  for (const auto& e : of_kind(events, EventKind::EVENT_REJECTED)) ADD_FAILURE() << e.detail();
  EXPECT_EQ(of_kind(events, EventKind::EVENT_AREA_UNBLOCKED).size(), 1u);
  for (int k = 0; k < 600; ++k) h.step();
  EXPECT_GT(max_x_of_group_b(), -6.0);
}

// The scene's hazard time table in a session (docs/hazards.md): the row that closes the forward
// corridor at 3 s is an event like a designer's input, and everyone is rerouted.
TEST(SessionHost, TheHazardTimeTableRowsAreEvents) {
  HostOptions o;
  o.seed = 1;
  SessionHost h(scene::load_scene(VELOS_SOURCE_DIR "/scenes/hazard-fire", "fire"), o);
  std::vector<Event> events;
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(h.step());
    for (auto& e : h.take_events()) events.push_back(std::move(e));
  }
  const auto changed = of_kind(events, EventKind::EVENT_HAZARD_CHANGED);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].subject(), "fwd-corridor");
  EXPECT_EQ(changed[0].detail(), "impassable (time table)");
  EXPECT_NEAR(changed[0].sim_time(), 3.0, 0.051);
  EXPECT_EQ(of_kind(events, EventKind::EVENT_REROUTED).size(), 40u);
}
