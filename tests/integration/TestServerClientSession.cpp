#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/DomainIds.hpp"
#include "tests/support/Process.hpp"

using namespace std::chrono_literals;
using velos::test::Process;

namespace {

nlohmann::json last_json_line(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto start = out.rfind('\n', end);
  return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1));
}

// velos-server and velos-client in two processes on one domain: the client receives the
// generated SessionInfo and AgentFrame types, and its view of the end of the session is what the
// in-process host (velos-sim) computes for the same scene and seed.
void run_session(std::uint32_t domain, const std::string& transport) {
  const auto dir = velos::test::fresh_dir("session-" + transport);
  const std::string d = std::to_string(domain);
  Process client({VELOS_CLIENT, "--domain", d, "--transport", transport, "--role", "observer",
                  "--name", "obs", "--timeout", "60"}, dir);
  Process server({VELOS_SERVER, VELOS_SCENE, "--seed", "7", "--domain", d, "--transport", transport,
                  "--speed", "50", "--wait-subscribers", "1", "--wait-timeout", "30"}, dir);
  const auto s = server.wait(90s);
  const auto c = client.wait(90s);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(c.exit_code, 0) << c.err << c.out;

  const auto reference = velos::test::run_process(
      {VELOS_SIM, "run", VELOS_SCENE, "--seed", "7", "--out", (dir / "sim").string()}, dir, 60s);
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  nlohmann::json summary;
  std::ifstream(dir / "sim" / "summary.json") >> summary;

  const auto view = last_json_line(c.out);
  EXPECT_EQ(view["status"], "finished");
  EXPECT_EQ(view["scene"], summary["scene"]);
  EXPECT_EQ(view["agents"], summary["agents"]);
  EXPECT_EQ(view["arrived"], summary["arrived"]);
  EXPECT_EQ(view["final_tick"], summary["ticks"]);
  EXPECT_GE(view["frames"].get<int>(), 1);
  EXPECT_LE(view["last_frame_tick"].get<std::uint64_t>(), view["final_tick"].get<std::uint64_t>());
}

}  // namespace

TEST(ServerClientSession, SharedMemory) { run_session(velos::test::domain::kServerClientSession, "shm"); }

TEST(ServerClientSession, LocalhostUdp) {
  run_session(velos::test::domain::kServerClientSessionUdp, "udp-localhost");
}

// A client alone on an empty domain gives up by itself, with status 1 and a reason.
TEST(ServerClientSession, ClientWithoutServerTimesOut) {
  const auto dir = velos::test::fresh_dir("lonely-client");
  const auto r = velos::test::run_process(
      {VELOS_CLIENT, "--domain", std::to_string(velos::test::domain::kLateClient), "--timeout", "1"},
      dir, 20s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no session found"), std::string::npos) << r.err;
}

// Two sessions on one domain, kept apart by partition: each client sees only its own.
TEST(ServerClientSession, PartitionsKeepSessionsApart) {
  const auto dir = velos::test::fresh_dir("partitions");
  const std::string d = std::to_string(velos::test::domain::kPartitions);
  Process a({VELOS_SERVER, VELOS_SCENE, "--domain", d, "--partition", "deck5-a", "--speed", "20"}, dir);
  Process b({VELOS_SERVER, VELOS_SOURCE_DIR "/scenes/ropax-deck5-session", "--domain", d, "--partition", "deck5-b", "--speed",
             "40"}, dir);
  Process ca({VELOS_CLIENT, "--domain", d, "--partition", "deck5-a", "--name", "ca", "--timeout", "60"}, dir);
  Process cb({VELOS_CLIENT, "--domain", d, "--partition", "deck5-b", "--name", "cb", "--timeout", "60"}, dir);
  const auto ra = ca.wait(90s), rb = cb.wait(90s);
  EXPECT_EQ(a.wait(30s).exit_code, 0);
  EXPECT_EQ(b.wait(30s).exit_code, 0);
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(last_json_line(ra.out)["scene"], "ropax-deck5");
  EXPECT_EQ(last_json_line(ra.out)["agents"], 20);
  EXPECT_EQ(last_json_line(rb.out)["scene"], "ropax-deck5-session");
  EXPECT_EQ(last_json_line(rb.out)["agents"], 16);
}
