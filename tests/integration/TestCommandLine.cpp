#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/Process.hpp"

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Bad input: a message naming file, line and column, exit status 2, nothing written.
TEST(CommandLine, BadSceneGivesLocatedErrorAndStatusTwo) {
  const auto dir = velos::test::fresh_dir("cli-bad-scene");
  std::ofstream(dir / "scene.yaml") << "velos_scene: 1\nname: x\nsimulation: {dt: -1}\n";
  const auto r = velos::test::run_process({VELOS_SIM, "run", dir.string(), "--out", (dir / "out").string()},
                                          dir, 30s);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scene.yaml:3:18: simulation.dt is -1, out of range; expected a number in [0.0001, 1]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CommandLine, MissingSceneAndBadFlagsGiveStatusTwo) {
  const auto dir = velos::test::fresh_dir("cli-missing");
  EXPECT_EQ(velos::test::run_process({VELOS_SIM, "run", "/no/such/scene", "--out", dir.string()}, dir, 30s).exit_code, 2);
  EXPECT_EQ(velos::test::run_process({VELOS_SIM, "run"}, dir, 30s).exit_code, 2);
  EXPECT_EQ(velos::test::run_process({VELOS_SERVER, "/no/such/scene", "--domain", "7"}, dir, 30s).exit_code, 2);
  EXPECT_EQ(velos::test::run_process({VELOS_SERVER, VELOS_SCENE, "--domain", "999"}, dir, 30s).exit_code, 2);
  EXPECT_EQ(velos::test::run_process({VELOS_CLIENT, "--role", "pilot"}, dir, 30s).exit_code, 2);
}

TEST(CommandLine, HelpExitsZero) {
  const auto dir = velos::test::fresh_dir("cli-help");
  for (const char* exe : {VELOS_SIM, VELOS_SERVER, VELOS_CLIENT}) {
    const auto r = velos::test::run_process({exe, "--help"}, dir, 30s);
    EXPECT_EQ(r.exit_code, 0) << exe;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << exe;
  }
}

// The shipped scene runs end to end in-process and everyone reaches point C.
TEST(CommandLine, ShippedSceneRunsEndToEnd) {
  const auto dir = velos::test::fresh_dir("cli-ropax");
  const auto r = velos::test::run_process({VELOS_SIM, "run", VELOS_SCENE, "--seed", "1", "--out", dir.string()},
                                          dir, 60s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream csv(dir / "arrivals.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "agent,group,t_start,t_arrival,mii_count,time_lost_s");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find(",,"), std::string::npos) << "agent did not arrive: " << line;
  }
  EXPECT_EQ(rows, 20);
  EXPECT_TRUE(fs::exists(dir / "trajectories.sqlite"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

// --threads splits the crowd's step; the run's results stay bit-identical (the core's guarantee).
TEST(CommandLine, RunOnTwoThreadsEqualsOneThread) {
  const auto dir = velos::test::fresh_dir("cli-threads");
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  for (const char* threads : {"1", "2"}) {
    const auto r = velos::test::run_process({VELOS_SIM, "run", VELOS_SCENE, "--case", "tipping", "--threads", threads, "--out",
                                             (dir / threads).string()},
                                            dir, 120s);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string one = slurp(dir / "1" / "arrivals.csv");
  EXPECT_GT(one.size(), 100u);
  EXPECT_EQ(one, slurp(dir / "2" / "arrivals.csv"));
  EXPECT_EQ(slurp(dir / "1" / "trajectories.sqlite"), slurp(dir / "2" / "trajectories.sqlite"));
  EXPECT_EQ(velos::test::run_process({VELOS_SIM, "run", VELOS_SCENE, "--threads", "0", "--out", (dir / "0").string()}, dir, 30s).exit_code,
            2);
}
