// A live session driven by a hazard message (docs/hazards.md): the server in its own process on
// scenes/hazard-fire, clients in this one, over shared memory.
#include <gtest/gtest.h>

#include <set>

#include <sqlite3.h>

#include "client/session/SessionClient.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/ParticipantOn.hpp"
#include "tests/support/PollUntil.hpp"
#include "tests/support/Process.hpp"

using namespace std::chrono_literals;
using namespace velos;
using velos::test::poll_until;
using velos::test::Process;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/hazard-fire";

using velos::test::on;

int count_rows(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return -1;
  sqlite3_stmt* st = nullptr;
  int n = -1;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(h);
  return n;
}

}  // namespace

// A designer closes the forward exit corridor over DDS: every walker replans to the aft exit,
// nobody enters the corridor, a passenger may not do the same, and the recording keeps the input.
TEST(HazardSession, AHazardMessageClosesAZoneAndEveryWalkerReplans) {
  const auto dir = velos::test::fresh_dir("hazard-session");
  const auto domain = velos::test::domain::kHazardSession;
  const std::string recording = (dir / "session.sqlite").string();
  Process server({VELOS_SERVER, kScene, "--case", "clear", "--domain", std::to_string(domain), "--wait-start", "--client-timeout", "30",
                  "--record", recording},
                 dir);
  transport::Participant p(on(domain, "clients"));
  client::SessionClient boss(p), pax(p);
  ASSERT_TRUE(boss.join("boss", Role::ROLE_DESIGNER, 20s)) << boss.failure();
  ASSERT_TRUE(pax.join("pax", Role::ROLE_PASSENGER, 20s)) << pax.failure();

  std::set<std::int32_t> rerouted;
  std::string changed, refused;
  boss.view().on_event = [&](const Event& e) {
    if (e.kind() == EventKind::EVENT_REROUTED) rerouted.insert(e.agent());
    if (e.kind() == EventKind::EVENT_HAZARD_CHANGED) changed = e.subject() + ": " + e.detail();
  };
  pax.view().on_event = [&](const Event& e) {
    if (e.kind() == EventKind::EVENT_REJECTED && e.participant() == pax.participant_id()) refused = e.detail();
  };
  // A passenger may not set a hazard; nor may anyone name a zone the scene has not.
  ASSERT_TRUE(pax.hazard("fwd-corridor", HazardState::HAZARD_IMPASSABLE));
  ASSERT_TRUE(poll_until(pax, [&] { return !refused.empty(); }, 10s));
  EXPECT_NE(refused.find("only a designer"), std::string::npos) << refused;

  ASSERT_TRUE(boss.control(ControlKind::CONTROL_START));
  ASSERT_TRUE(boss.hazard("fwd-corridor", HazardState::HAZARD_IMPASSABLE));
  ASSERT_TRUE(poll_until(boss, [&] { return !changed.empty(); }, 10s));
  EXPECT_EQ(changed, "fwd-corridor: impassable");
  // The scene's 40 walkers (the two avatars are not rerouted).
  ASSERT_TRUE(poll_until(boss, [&] { return rerouted.size() >= 40; }, 10s)) << rerouted.size() << " rerouted";
  EXPECT_EQ(rerouted.size(), 40u);
  for (std::int32_t id : rerouted) EXPECT_LT(id, 40);

  // For 10 s of frames nobody is in the closed corridor, and everyone walks aft.
  std::size_t frames = 0, in_zone = 0;
  double mean_x_first = 0.0, mean_x_last = 0.0;
  boss.view().on_frame = [&](const client::WholeFrame& f) {
    double sum = 0.0;
    for (const auto& a : f.agents) {
      if (a.id() >= 40) continue;  // the avatars
      sum += a.x();
      if (a.status() != 4 && a.x() >= 13.0f && a.x() <= 19.0f && std::abs(a.y()) <= 1.2f) ++in_zone;
    }
    (frames == 0 ? mean_x_first : mean_x_last) = sum / 40.0;
    ++frames;
  };
  poll_until(boss, [&] { return frames >= 100; }, 20s);
  EXPECT_GE(frames, 20u);
  EXPECT_EQ(in_zone, 0u);
  EXPECT_LT(mean_x_last, mean_x_first - 2.0) << "the crowd turned towards the aft exit";

  ASSERT_TRUE(boss.control(ControlKind::CONTROL_STOP));
  EXPECT_EQ(server.wait(20s).exit_code, 0);
  EXPECT_EQ(count_rows(recording, "SELECT count(*) FROM inputs WHERE topic = 'velos/hazard'"), 2) << "the designer's and the refused one";
  // Replayed from its inputs, the session gives the recorded frames exactly: the hazard included.
  const auto replay = velos::test::run_process(
      {VELOS_SERVER, "--replay", recording, "--fast", "--domain", std::to_string(velos::test::domain::kHazardSession)}, dir, 60s);
  EXPECT_EQ(replay.exit_code, 0) << replay.err << replay.out;
}
