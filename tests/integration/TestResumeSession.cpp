#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "client/session/SessionClient.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/PollUntil.hpp"
#include "tests/support/Process.hpp"

// A server killed with SIGKILL, and the session resumed from its recording's last checkpoint by
// another server process; the client here carries on through it, as a user's would.

using namespace std::chrono_literals;
using namespace velos;
using velos::test::poll_until;
using velos::test::Process;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";


std::uint64_t tick_of(const client::SessionClient& c) { return c.view().frame() ? c.view().frame()->tick : 0; }

}  // namespace

// Killed mid-session and resumed: the client keeps its avatar and its inputs are taken as before,
// and the whole recording (before the kill and after the resume) replays to identical frames:
// the resumed session is the one that would have run had the server never been killed.
TEST(ResumeSession, AKilledServerGoesOnFromItsCheckpointBitIdentical) {
  const auto dir = velos::test::fresh_dir("resume-killed");
  const auto domain = velos::test::domain::kResume;
  const auto rec = (dir / "session.sqlite").string();
  Process first({VELOS_SERVER, kScene, "--domain", std::to_string(domain), "--record", rec, "--checkpoint-every", "0.2",
                 "--client-timeout", "30", "--speed", "4", "--transport", "udp-localhost"},
                dir);
  transport::ParticipantOptions po;
  po.domain = domain;
  // Over UDP: over shared memory a resumed server misses, about one run in two, the inputs a
  // client wrote to its killed predecessor (docs/sessions.md, "Resuming a killed server").
  po.transport = transport::Transport::Localhost;
  transport::Participant p(po);
  client::SessionClient boss(p);
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  const std::int32_t avatar = boss.avatar();
  ASSERT_TRUE(boss.move(0.6, 0.0));
  ASSERT_TRUE(boss.crew(CrewActionKind::CREW_OPEN_DOOR, "D3"));
  ASSERT_TRUE(poll_until(boss, [&] { return tick_of(boss) >= 150; }, 30s));
  std::this_thread::sleep_for(600ms);  // a checkpoint or two after the inputs
  first.kill();
  first.wait(10s);
  const std::uint64_t killed_at = tick_of(boss);

  Process second({VELOS_SERVER, "--resume", rec, "--domain", std::to_string(domain), "--client-timeout", "30", "--speed", "4", "--transport", "udp-localhost"},
                 dir);
  ASSERT_TRUE(poll_until(boss, [&] { return tick_of(boss) > killed_at + 40; }, 40s)) << second.err_so_far();
  EXPECT_EQ(boss.participant_id(), 1u);
  EXPECT_EQ(boss.avatar(), avatar);
  ASSERT_TRUE(boss.move(0.0, 0.4));  // taken as from the same client as before the kill
  auto avatar_vy = [&] {
    if (!boss.view().frame()) return 0.0f;
    for (const auto& a : boss.view().frame()->agents)
      if (static_cast<std::int32_t>(a.id()) == avatar) return a.vy();
    return 0.0f;
  };
  ASSERT_TRUE(poll_until(boss, [&] { return avatar_vy() > 0.2f; }, 30s)) << "the move after the resume was not applied";
  const std::uint64_t moved_at = tick_of(boss);
  ASSERT_TRUE(poll_until(boss, [&] { return tick_of(boss) > moved_at + 40; }, 20s));
  EXPECT_EQ(boss.rejections(), 0u) << boss.last_rejection();
  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  const auto done = second.wait(30s);
  ASSERT_EQ(done.exit_code, 0) << done.err;
  EXPECT_NE(done.err.find("resuming"), std::string::npos) << done.err;

  const server::SessionReader r(rec);
  int moves = 0;
  std::uint64_t last_move_tick = 0;
  for (const auto& in : r.inputs())
    if (in.topic == "velos/avatar") {
      ++moves;
      last_move_tick = in.tick;
    }
  EXPECT_EQ(moves, 2);
  EXPECT_GT(last_move_tick, killed_at);
  const auto ticks = r.frame_ticks();
  ASSERT_FALSE(ticks.empty());
  EXPECT_GT(ticks.back().second, moved_at + 40);

  const auto replay = velos::test::run_process({VELOS_SERVER, "--replay", rec}, dir, 120s);
  EXPECT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_NE(replay.out.find("every frame identical to the recording"), std::string::npos) << replay.out;
}

// What cannot be resumed says why, with exit status 2: a file that is no recording, a finished session.
TEST(ResumeSession, RefusesWhatCannotBeResumedSayingWhy) {
  const auto dir = velos::test::fresh_dir("resume-refused");
  {
    std::ofstream junk(dir / "junk.sqlite");
    junk << "not a database at all";
  }
  auto r = velos::test::run_process({VELOS_SERVER, "--resume", (dir / "junk.sqlite").string(), "--domain", "0"}, dir, 30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("junk.sqlite"), std::string::npos) << r.err;

  const auto rec = (dir / "finished.sqlite").string();
  const auto run = velos::test::run_process({VELOS_SERVER, kScene, "--domain", std::to_string(velos::test::domain::kResumeRefused),
                                             "--fast", "--record", rec},
                                            dir, 120s);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  r = velos::test::run_process({VELOS_SERVER, "--resume", rec, "--domain", std::to_string(velos::test::domain::kResumeRefused)}, dir, 60s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nothing to resume"), std::string::npos) << r.err;
}
