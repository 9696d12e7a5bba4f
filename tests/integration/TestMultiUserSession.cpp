#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/DomainIds.hpp"
#include "tests/support/Process.hpp"

// A multi-user session, every participant its own process over shared memory: one server, a
// designer, a crew member and a passenger (avatars, driven by the shipped scripts), and an
// observer. Then the recording is replayed, and a tampered copy of it is caught.

using namespace std::chrono_literals;
using velos::test::Process;
namespace fs = std::filesystem;

namespace {

const std::string kScene = VELOS_SOURCE_DIR "/scenes/ropax-deck5-session";
const std::string kScripts = kScene + "/scripts/";

nlohmann::json last_json_line(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto start = out.rfind('\n', end);
  return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1));
}

class Db {
 public:
  explicit Db(const fs::path& file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
      throw std::runtime_error("cannot open " + file.string());
  }
  ~Db() { sqlite3_close(db_); }
  /// The rows of `sql`, each column as text.
  std::vector<std::vector<std::string>> rows(const std::string& sql) const {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("bad SQL: ") + sqlite3_errmsg(db_));
    std::vector<std::vector<std::string>> out;
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        const auto* t = sqlite3_column_text(s, i);
        row.emplace_back(t ? reinterpret_cast<const char*>(t) : "");
      }
      out.push_back(std::move(row));
    }
    sqlite3_finalize(s);
    return out;
  }
  double number(const std::string& sql) const {
    const auto r = rows(sql);
    return r.empty() || r[0].empty() || r[0][0].empty() ? std::nan("") : std::stod(r[0][0]);
  }
  void exec(const std::string& sql) { sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr); }

 private:
  sqlite3* db_{nullptr};
};

}  // namespace

TEST(MultiUserSession, CrewDesignerPassengerAndObserverThenReplay) {
  const auto dir = velos::test::fresh_dir("multi-user");
  const std::string d = std::to_string(velos::test::domain::kMultiUserSession);
  const fs::path rec = dir / "session.sqlite";
  // The server waits for the designer's start; at 4x real time the walk takes about 11 s.
  Process server({VELOS_SERVER, kScene, "--domain", d, "--speed", "4", "--wait-start", "--record", rec.string()}, dir);
  auto client = [&](const std::string& name, const std::string& role, const std::string& script) {
    std::vector<std::string> argv{VELOS_CLIENT, "--domain", d, "--name", name, "--role", role, "--timeout", "90"};
    if (!script.empty()) argv.insert(argv.end(), {"--script", kScripts + script});
    else argv.insert(argv.end(), {"--frames", (dir / "observer.csv").string()});
    return std::make_unique<Process>(argv, dir);
  };
  auto designer = client("designer", "designer", "designer.yaml");
  auto crew = client("crew", "crew", "crew.yaml");
  auto passenger = client("pax", "passenger", "passenger.yaml");
  auto observer = client("obs", "observer", "");
  const auto o = observer->wait(100s), c = crew->wait(100s), p = passenger->wait(100s), g = designer->wait(100s);
  const auto s = server.wait(30s);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(g.exit_code, 0) << g.err << g.out;
  ASSERT_EQ(c.exit_code, 0) << c.err << c.out;  // its script expects all 16 arrived
  ASSERT_EQ(p.exit_code, 0) << p.err << p.out;
  ASSERT_EQ(o.exit_code, 0) << o.err << o.out;
  EXPECT_EQ(last_json_line(o.out)["status"], "finished");

  const Db db(rec);
  // The crew opened D3 at 5 s; before that, group A (agents 0-7, behind it) had no route, and none
  // of them arrived before it opened; all did after, through the doorway (x -7.0..-6.4, |y| 3.4..5.4).
  // The script acts when it sees 5 s; the server applies it at its next tick or the one after.
  const double dt = db.number("SELECT value FROM meta WHERE key = 'dt'");
  const double opened = db.number("SELECT tick FROM events WHERE kind = 'door_opened' AND subject = 'D3'");
  ASSERT_FALSE(std::isnan(opened));
  EXPECT_NEAR(db.number("SELECT t FROM events WHERE kind = 'door_opened'"), 5.0, 2 * dt + 1e-9);
  EXPECT_EQ(db.number("SELECT count(*) FROM events WHERE kind = 'no_route' AND agent < 8"), 8);
  EXPECT_EQ(db.number("SELECT count(*) FROM events WHERE kind = 'arrived' AND agent < 8 AND tick > " + std::to_string(opened)), 8);
  EXPECT_EQ(db.number("SELECT count(*) FROM events WHERE kind = 'arrived'"), 16);
  EXPECT_EQ(db.number("SELECT count(DISTINCT agent) FROM frames WHERE agent < 8 AND x > -6.0 AND y > 3.4 AND y < 5.4"), 8);
  EXPECT_LT(db.number("SELECT max(x) FROM frames WHERE agent < 8 AND tick < " + std::to_string(opened)), -6.4);

  // The designer paused at 2 s and resumed: no tick passed in between, and both are recorded.
  const double paused = db.number("SELECT tick FROM events WHERE kind = 'paused'");
  const double resumed = db.number("SELECT tick FROM events WHERE kind = 'resumed'");
  EXPECT_NEAR(db.number("SELECT t FROM events WHERE kind = 'paused'"), 2.0, 2 * dt + 1e-9);
  EXPECT_EQ(paused, resumed);
  EXPECT_EQ(db.number("SELECT count(*) FROM events WHERE kind = 'rejected'"), 0);

  // The passenger avatar stood in group A's way (its target, -1.0 2.2, is on their line to C):
  // the crowd kept its distance. Body centres of two people closer than 0.2 m would overlap.
  const double avatar = db.number("SELECT agent FROM events WHERE kind = 'joined' AND subject = 'passenger'");
  const auto standing = db.rows("SELECT x, y FROM frames WHERE agent = " + std::to_string(avatar) + " ORDER BY tick DESC LIMIT 1");
  ASSERT_EQ(standing.size(), 1u);
  EXPECT_NEAR(std::stod(standing[0][0]), -1.0, 0.1);
  EXPECT_NEAR(std::stod(standing[0][1]), 2.2, 0.1);
  const double clearance = db.number(
      "SELECT min(sqrt((a.x-b.x)*(a.x-b.x)+(a.y-b.y)*(a.y-b.y))) FROM frames a JOIN frames b ON a.run = b.run AND "
      "a.tick = b.tick WHERE a.agent = " + std::to_string(avatar) + " AND b.flags = 0 AND b.status = 2");
  EXPECT_GT(clearance, 0.2);

  // The observer's frames are the server's, value for value, at every tick it received whole.
  std::ifstream csv(dir / "observer.csv");
  std::string line;
  std::getline(csv, line);
  std::map<std::string, std::string> recorded;
  for (const auto& r : db.rows("SELECT tick, agent, deck, x, y, vx, vy, status, flags FROM frames"))
    recorded[r[0] + "/" + r[1]] = r[2] + "," + r[3] + "," + r[4] + "," + r[5] + "," + r[6] + "," + r[7] + "," + r[8];
  std::size_t compared = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 10u) << line;
    const auto it = recorded.find(f[0] + "/" + f[2]);
    if (it == recorded.end()) continue;  // a frame sent for a joiner at once, not on the recording's cadence
    std::stringstream want(it->second);
    std::vector<double> w;
    for (std::string x; std::getline(want, x, ',');) w.push_back(std::stod(x));
    ASSERT_EQ(w.size(), 7u);
    EXPECT_EQ(std::stod(f[3]), w[0]);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(static_cast<float>(std::stod(f[4 + k])), static_cast<float>(w[1 + k])) << line;
    EXPECT_EQ(std::stod(f[8]), w[5]);
    EXPECT_EQ(std::stod(f[9]), w[6]);
    ++compared;
  }
  EXPECT_GT(compared, 19u * 300u) << "the observer should have seen most of the ~430 frames";

  // The recording replays to identical frames (and is published while it does) ...
  const auto replay = velos::test::run_process(
      {VELOS_SERVER, "--replay", rec.string(), "--fast", "--domain", std::to_string(velos::test::domain::kMultiUserReplay)}, dir, 60s);
  ASSERT_EQ(replay.exit_code, 0) << replay.err << replay.out;
  EXPECT_NE(replay.out.find("every frame identical"), std::string::npos) << replay.out;

  // velos-sim reports the recorded session like a batch of one run: everyone arrived, as live.
  const auto report = velos::test::run_process({VELOS_SIM, "report", rec.string(), "--out", (dir / "report").string()}, dir, 60s);
  ASSERT_EQ(report.exit_code, 0) << report.err << report.out;
  EXPECT_TRUE(fs::exists(dir / "report" / "report.html"));
  nlohmann::json summary;
  std::ifstream(dir / "report" / "summary.json") >> summary;
  EXPECT_EQ(summary["cases"]["base"]["agents_per_run"], 16) << summary.dump();
  EXPECT_EQ(summary["cases"]["base"]["runs_all_arrived"], 1) << summary.dump();

  // ... and a recording changed by a millimetre is caught, at the tick it was changed.
  const fs::path tampered = dir / "tampered.sqlite";
  fs::copy_file(rec, tampered);
  {
    Db t(tampered);
    t.exec("UPDATE frames SET x = x + 0.001 WHERE agent = 3 AND tick = 400");
  }
  const auto caught = velos::test::run_process({VELOS_SERVER, "--replay", tampered.string(), "--fast", "--domain",
                                                std::to_string(velos::test::domain::kMultiUserReplay)}, dir, 60s);
  EXPECT_EQ(caught.exit_code, 1) << caught.err;
  EXPECT_NE(caught.err.find("tick 400: agent 3"), std::string::npos) << caught.err;
}

// A script that does not parse stops the client before it joins: status 2 and where.
TEST(MultiUserSession, MalformedScriptIsRefused) {
  const auto dir = velos::test::fresh_dir("bad-script");
  {
    std::ofstream(dir / "bad.yaml") << "- at: 1\n  do: open the pod bay doors\n";
  }
  const auto r = velos::test::run_process({VELOS_CLIENT, "--domain", std::to_string(velos::test::domain::kMultiUserSession),
                                           "--role", "crew", "--script", (dir / "bad.yaml").string()},
                                          dir, 20s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2"), std::string::npos) << r.err;
}

// A file that is not a recording is refused by the replay and the report: status 2 and why.
TEST(MultiUserSession, NotARecordingIsRefused) {
  const auto dir = velos::test::fresh_dir("not-a-recording");
  { std::ofstream(dir / "notes.sqlite") << "minutes of the design review\n"; }
  const auto replay = velos::test::run_process({VELOS_SERVER, "--replay", (dir / "notes.sqlite").string(), "--fast", "--domain",
                                                std::to_string(velos::test::domain::kMultiUserReplay)}, dir, 30s);
  EXPECT_EQ(replay.exit_code, 2);
  EXPECT_NE(replay.err.find("notes.sqlite: not a VELOS session recording"), std::string::npos) << replay.err;
  const auto report = velos::test::run_process({VELOS_SIM, "report", (dir / "notes.sqlite").string()}, dir, 30s);
  EXPECT_EQ(report.exit_code, 2);
  EXPECT_NE(report.err.find("not a VELOS session recording"), std::string::npos) << report.err;
}
