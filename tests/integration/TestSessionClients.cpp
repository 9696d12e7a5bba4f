#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <fstream>
#include <limits>
#include <optional>

#include "client/session/JoiningClient.hpp"
#include "client/session/SessionClient.hpp"
#include "idl/transport/AgentCodes.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/ParticipantOn.hpp"
#include "tests/support/PollUntil.hpp"
#include "tests/support/Process.hpp"

// Clients in this process (the client library), the server in its own, over shared memory.

using namespace std::chrono_literals;
using namespace velos;
using velos::test::poll_until;
using velos::test::Process;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";

using velos::test::on;


const ParticipantInfo* find(const client::SessionClient& c, std::uint32_t id) {
  if (!c.view().session()) return nullptr;
  for (const auto& p : c.view().session()->participants())
    if (p.id() == id) return &p;
  return nullptr;
}

}  // namespace

// A client that joins a session long after it started gets the session state and a whole frame
// of the current tick at once: the session is on a reliable transient-local topic, and the server
// publishes the current frame when a participant joins, even while it waits for its start.
TEST(SessionClients, LateJoinerGetsSessionAndFrameAtOnce) {
  const auto dir = velos::test::fresh_dir("late-joiner");
  const auto domain = velos::test::domain::kLateJoiner;
  Process server({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--wait-start", "--client-timeout", "30"}, dir);
  transport::Participant p(on(domain, "late"));
  client::SessionClient early(p);
  ASSERT_TRUE(early.join("early", Role::ROLE_DESIGNER, 20s)) << early.failure();
  ASSERT_TRUE(early.control(ControlKind::CONTROL_START));
  // Let it run a while, then join a second client (its own participant) late.
  ASSERT_TRUE(poll_until(early, [&] { return early.view().frame() && early.view().frame()->sim_time >= 2.0; }, 20s));
  ASSERT_TRUE(early.control(ControlKind::CONTROL_PAUSE));
  ASSERT_TRUE(poll_until(early, [&] { return early.view().session()->status() == SessionStatus::SESSION_PAUSED; }, 10s));

  transport::Participant q(on(domain, "late-2"));
  client::SessionClient late(q);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(late.join("late", Role::ROLE_OBSERVER, 10s)) << late.failure();
  ASSERT_TRUE(poll_until(late, [&] { return late.view().frame().has_value(); }, 5s));
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_LT(waited, 2s) << "discovery takes milliseconds here; 2 s is the bound of its worst outliers";
  ASSERT_TRUE(late.view().session());
  EXPECT_EQ(late.view().session()->status(), SessionStatus::SESSION_PAUSED);
  EXPECT_GE(late.view().frame()->sim_time, 2.0);
  EXPECT_EQ(late.view().frame()->tick, late.view().session()->tick());
  EXPECT_EQ(late.view().frame()->agents.size(), 17u);  // 16 passengers and the designer's avatar
  ASSERT_TRUE(early.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// A client killed mid-session (SIGKILL: no leave, no goodbye) is removed after the timeout with
// its avatar, and the server goes on stepping.
TEST(SessionClients, KilledClientIsRemovedAndServerGoesOn) {
  const auto dir = velos::test::fresh_dir("killed-client");
  const auto domain = velos::test::domain::kKilledClient;
  const std::string d = std::to_string(domain);
  Process server({VELOS_SERVER, kScene, "--domain", d, "--speed", "2", "--client-timeout", "1.5"}, dir);
  transport::Participant p(on(domain, "watcher"));
  client::SessionClient watcher(p);
  ASSERT_TRUE(watcher.join("watcher", Role::ROLE_DESIGNER, 20s)) << watcher.failure();
  {
    std::ofstream(dir / "stay.yaml") << "- wait until: time > 1000\n";
  }
  Process victim({VELOS_CLIENT, "--domain", d, "--name", "victim", "--role", "passenger", "--script",
                  (dir / "stay.yaml").string(), "--timeout", "60"}, dir);
  std::uint32_t victim_id = 0;
  std::int32_t victim_avatar = -1;
  ASSERT_TRUE(poll_until(watcher, [&] {
    for (const auto& q : watcher.view().session()->participants())
      if (q.name() == "victim") {
        victim_id = q.id();
        victim_avatar = q.avatar();
      }
    return victim_id != 0;
  }, 20s));
  ASSERT_GE(victim_avatar, 0);
  // Wait until its avatar is in the frames, then kill it.
  ASSERT_TRUE(poll_until(watcher, [&] {
    return watcher.view().frame() && watcher.view().frame()->agents.size() > static_cast<std::size_t>(victim_avatar);
  }, 10s));
  victim.kill();
  const auto killed_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(poll_until(watcher, [&] { return find(watcher, victim_id) == nullptr; }, 10s))
      << "the killed client is still a participant";
  const auto removed_after = std::chrono::steady_clock::now() - killed_at;
  EXPECT_GT(removed_after, 900ms);  // not before its timeout (1.5 s since its last heartbeat, 0.5 s apart)
  EXPECT_LT(removed_after, 5s);
  const std::uint64_t tick = watcher.view().frame()->tick;
  ASSERT_TRUE(poll_until(watcher, [&] {
    const auto& f = watcher.view().frame();
    return f->tick > tick + 10 && f->agents[static_cast<std::size_t>(victim_avatar)].status() == transport::agent_status::kRemoved;
  }, 10s)) << "the server should go on, with the avatar removed";
  ASSERT_TRUE(watcher.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// Bad inputs are rejected with an event that says why, and the server goes on: another's avatar,
// numbers that are not finite, a role's limits, unknown names.
TEST(SessionClients, BadInputsAreRejectedWithReasons) {
  const auto dir = velos::test::fresh_dir("bad-inputs");
  const auto domain = velos::test::domain::kBadInputs;
  Process server({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--wait-start", "--client-timeout", "30"}, dir);
  transport::Participant p(on(domain, "clients"));
  client::SessionClient pax(p), obs(p);
  ASSERT_TRUE(pax.join("pax", Role::ROLE_PASSENGER, 20s)) << pax.failure();
  ASSERT_TRUE(obs.join("obs", Role::ROLE_OBSERVER, 20s)) << obs.failure();

  auto expect_rejected = [&](client::SessionClient& who, auto send, const std::string& reason) {
    const auto before = who.rejections();
    ASSERT_TRUE(send());
    ASSERT_TRUE(poll_until(who, [&] { return who.rejections() > before; }, 5s)) << "no rejection for: " << reason;
    EXPECT_NE(who.last_rejection().find(reason), std::string::npos) << who.last_rejection();
  };
  AvatarInput other;
  other.participant(pax.participant_id());
  other.seq(1000);
  other.avatar(3);  // a passenger of the crowd, not its avatar
  expect_rejected(pax, [&] { return pax.send(other); }, "only its own avatar");
  expect_rejected(pax, [&] { return pax.move(std::numeric_limits<double>::quiet_NaN(), 0.0); }, "not a finite number");
  expect_rejected(pax, [&] { return pax.crew(CrewActionKind::CREW_OPEN_DOOR, "D3"); }, "may not act as crew");
  expect_rejected(pax, [&] { return pax.control(ControlKind::CONTROL_PAUSE); }, "only a designer");
  expect_rejected(obs, [&] { return obs.move(1.0, 0.0); }, "has no avatar");
  // What the gateway stops for a browser, the server stops for any client (web_observer_refused).
  expect_rejected(obs, [&] { return obs.control(ControlKind::CONTROL_PAUSE); }, "only a designer");
  // The server went on: a designer starts it, and the passenger's good input moves its avatar.
  client::SessionClient boss(p);
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_START));
  ASSERT_TRUE(pax.move(1.0, 0.0));
  const auto avatar = static_cast<std::size_t>(pax.avatar());
  ASSERT_TRUE(poll_until(pax, [&] { return pax.view().frame() && pax.view().frame()->agents.size() > avatar; }, 10s));
  const float x0 = pax.view().frame()->agents[avatar].x();
  EXPECT_TRUE(poll_until(pax, [&] { return pax.view().frame()->agents[avatar].x() > x0 + 0.5f; }, 10s));
  EXPECT_EQ(pax.rejections(), 4u);
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// A client that floods the server is held to its rate (60 inputs/s, 120 at once): the excess is
// rejected with the reason (in a notice a second, with the count), the rest applied, and the
// session goes on for everyone.
TEST(SessionClients, FloodIsHeldToTheRate) {
  const auto dir = velos::test::fresh_dir("flood");
  const auto domain = velos::test::domain::kFlood;
  Process server({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--client-timeout", "30"}, dir);
  transport::Participant p(on(domain, "flood"));
  client::SessionClient pax(p), boss(p);
  ASSERT_TRUE(pax.join("pax", Role::ROLE_PASSENGER, 20s)) << pax.failure();
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  // 250 at once (the client's own writer holds 1,024 unacknowledged inputs).
  for (int k = 0; k < 250; ++k) ASSERT_TRUE(pax.move(0.5, 0.0)) << k;
  ASSERT_TRUE(poll_until(pax, [&] { return pax.refused_inputs() >= 100; }, 10s)) << pax.refused_inputs() << " refused";
  EXPECT_LE(pax.refused_inputs(), 130u);  // the burst of 120 (and what the time they took refilled) got through
  // Told in a rejection at once and one a second after it, not one per refused input.
  EXPECT_LE(pax.rejections(), 3u);
  EXPECT_NE(pax.last_rejection().find("more than 60 inputs per s"), std::string::npos) << pax.last_rejection();
  const std::uint64_t tick = boss.view().frame() ? boss.view().frame()->tick : 0;
  EXPECT_TRUE(poll_until(boss, [&] { return boss.view().frame() && boss.view().frame()->tick > tick + 10; }, 10s));
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// No client can act as another: inputs claiming a participant are accepted only from the DDS
// participant that joined as it.
TEST(SessionClients, ImpersonationIsRefused) {
  const auto dir = velos::test::fresh_dir("impersonation");
  const auto domain = velos::test::domain::kImpersonation;
  Process server({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--wait-start", "--client-timeout", "30"}, dir);
  transport::Participant p(on(domain, "designer")), q(on(domain, "rogue"));
  client::SessionClient boss(p), rogue(q);
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  ASSERT_TRUE(rogue.join("rogue", Role::ROLE_PASSENGER, 20s)) << rogue.failure();
  AvatarInput forged;
  forged.participant(boss.participant_id());
  forged.seq(1);
  forged.avatar(static_cast<std::uint32_t>(boss.avatar()));
  forged.mode(AvatarMode::AVATAR_VELOCITY);
  forged.x(1.0);
  ASSERT_TRUE(rogue.send(forged));
  ASSERT_TRUE(poll_until(boss, [&] { return boss.rejections() > 0; }, 5s));
  EXPECT_NE(boss.last_rejection().find("joined from another DDS participant"), std::string::npos) << boss.last_rejection();
  // The session is still the designer's to run.
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// One client flooding cannot delay the others: inputs are keyed by participant, and the server's
// reader holds at most 128 unread of each, so the flood waits on its own share. While a passenger
// writes as fast as it can, a designer's door is opened within a second.
TEST(SessionClients, AFloodingClientDoesNotDelayTheOthers) {
  const auto dir = velos::test::fresh_dir("flood-others");
  const auto domain = velos::test::domain::kFloodOthers;
  Process server({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--client-timeout", "30"}, dir);
  transport::Participant p(on(domain, "flood")), q(on(domain, "boss"));
  client::SessionClient pax(p), boss(q);
  ASSERT_TRUE(pax.join("pax", Role::ROLE_PASSENGER, 20s)) << pax.failure();
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  std::atomic<bool> flooding{true};
  std::atomic<std::uint64_t> written{0};
  std::thread flood([&] {
    while (flooding) written += pax.move(0.3, 0.0) ? 1 : 0;
  });
  std::this_thread::sleep_for(500ms);
  bool opened = false;
  auto seen = boss.view().on_event;
  boss.view().on_event = [&](const Event& e) {
    opened |= e.kind() == EventKind::EVENT_DOOR_OPENED && e.subject() == "D3";
    seen(e);
  };
  const auto sent = std::chrono::steady_clock::now();
  ASSERT_TRUE(boss.crew(CrewActionKind::CREW_OPEN_DOOR, "D3"));
  const bool in_time = poll_until(boss, [&] { return opened; }, 5s);
  const auto took = std::chrono::steady_clock::now() - sent;
  flooding = false;
  flood.join();
  ASSERT_TRUE(in_time);
  EXPECT_LT(took, 1s) << std::chrono::duration<double>(took).count() << " s, beside " << written.load() << " inputs of the flood";
  EXPECT_GT(written.load(), 1000u);
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// Sea-state and heading changes each rebuild the ship's motion: the session takes at most one a
// second (two at once, a sea state with its heading), whoever sends them.
TEST(SessionClients, SeaStateChangesAreHeldToTheirOwnRate) {
  const auto dir = velos::test::fresh_dir("sea-rate");
  const auto domain = velos::test::domain::kSeaRate;
  Process server({VELOS_SERVER, kScene, "--case", "beam-sea", "--domain", std::to_string(domain), "--client-timeout", "30"}, dir);
  transport::Participant p(on(domain, "boss"));
  client::SessionClient boss(p);
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(boss.control(ControlKind::CONTROL_SEA_STATE, 0, 2.0 + k, 10.0));
  ASSERT_TRUE(poll_until(boss, [&] { return boss.rejections() >= 3; }, 10s)) << boss.rejections();
  EXPECT_NE(boss.last_rejection().find("sea-state and heading changes: at most 1 per s"), std::string::npos) << boss.last_rejection();
  // A second later the session takes one again.
  std::this_thread::sleep_for(1200ms);
  const auto before = boss.rejections();
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_HEADING, 0, 0.5));
  ASSERT_TRUE(poll_until(boss, [&] { return boss.view().session() && std::abs(boss.view().session()->heading() - 0.5) < 1e-9; }, 10s));
  EXPECT_EQ(boss.rejections(), before);
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}

// A join that finds no session in its first window starts again on a fresh participant (the cure
// for a participant whose discovery never completes under load, docs/sessions.md), and gets in
// once a server is there: here the server starts only after the first window has passed.
TEST(JoiningClients, AJoinThatFindsNoSessionTriesAgainOnAFreshParticipant) {
  const auto dir = velos::test::fresh_dir("join-retry");
  const auto domain = velos::test::domain::kJoinRetry;
  client::JoiningClient pax(on(domain, "late"), {});
  std::optional<Process> server;
  std::thread starter([&] {
    std::this_thread::sleep_for(1500ms);
    server.emplace(std::vector<std::string>{VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--wait-start"}, dir);
  });
  const bool joined = pax.join("late", Role::ROLE_PASSENGER, 30s, 1s);
  starter.join();
  ASSERT_TRUE(joined) << pax.failure();
  EXPECT_GE(pax.attempts(), 2);
  EXPECT_GE(pax.client().avatar(), 0);
  // The session lists it once: the abandoned participants never joined.
  ASSERT_TRUE(poll_until(pax.client(), [&] { return pax.client().view().session().has_value(); }, 5s));
  EXPECT_EQ(pax.client().view().session()->participants().size(), 1u);
  server->terminate();
  EXPECT_EQ(server->wait(20s).exit_code, 0);
}

// A join the server refuses is not tried again: another participant would be refused too.
TEST(JoiningClients, ARefusedJoinIsNotTriedAgain) {
  const auto dir = velos::test::fresh_dir("join-refused");
  const auto domain = velos::test::domain::kJoinRejected;
  Process server({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--wait-start"}, dir);
  client::JoiningClient pax(on(domain, "long"), {});
  ASSERT_TRUE(poll_until(pax.client(), [&] { return pax.client().view().servers() > 0; }, 20s));
  // 5 s: the server answers a join it has discovered well within that (a retry would show).
  EXPECT_FALSE(pax.join(std::string(200, 'n'), Role::ROLE_PASSENGER, 30s, 5s));
  EXPECT_EQ(pax.attempts(), 1);
  EXPECT_NE(pax.failure().find("rejected the join"), std::string::npos) << pax.failure();
  server.terminate();
  EXPECT_EQ(server.wait(20s).exit_code, 0);
}
