// What a batch and its report say of hazards (docs/hazards.md, "The report"), run as a user runs
// velos-sim on a copy of the hazard example, its deck a real mesh through assimp and Recast. The
// copy has a second zone, the aft corridor, and a case `trapped` in which both exits close at 3 s.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/Process.hpp"

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using velos::test::run_process;
using velos::test::slurp;

namespace {

void replace_once(std::string& s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

// scenes/hazard-fire and the walking data it names, with the aft zone and the trapped case.
fs::path hazard_scene_copy(const fs::path& dir) {
  const fs::path source = fs::path(VELOS_SOURCE_DIR) / "scenes";
  fs::create_directories(dir / "scenes" / "data");
  fs::copy_file(source / "data" / "walking-on-tilted-decks.yaml", dir / "scenes" / "data" / "walking-on-tilted-decks.yaml");
  const fs::path scene = dir / "scenes" / "hazard-fire";
  fs::create_directories(scene);
  for (const char* f : {"scene.yaml", "deck.obj", "fire.csv", "smoke.csv", "water.csv", "flooding.csv"})
    fs::copy_file(source / "hazard-fire" / f, scene / f);
  std::string yaml = slurp(scene / "scene.yaml");
  replace_once(yaml, "    - {name: fwd-corridor, deck: 1, min: [13.0, -1.2], max: [19.0, 1.2]}\n",
               "    - {name: fwd-corridor, deck: 1, min: [13.0, -1.2], max: [19.0, 1.2]}\n"
               "    - {name: aft-corridor, deck: 1, min: [-19.0, -1.2], max: [-13.0, 1.2]}\n");
  replace_once(yaml, "cases:\n", "cases:\n  trapped:\n    hazards: {timeline: trapped.csv}\n");
  std::ofstream(scene / "scene.yaml") << yaml;
  std::ofstream(scene / "trapped.csv") << "t,area,state,speed_factor,visibility_m,water_depth_m\n"
                                          "3,fwd-corridor,impassable,,,\n3,aft-corridor,impassable,,,\n";
  return scene;
}

// The hazard files of a case folder, and the raw ones, are the same in `a` and `b`.
void expect_same_hazard_files(const fs::path& a, const fs::path& b) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || (name.rfind("hazard", 0) != 0 && name != "summary.json")) continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_EQ(slurp(e.path()), slurp(b / rel)) << rel;
    ++n;
  }
  EXPECT_GE(n, 3u * 8u) << "three cases of hazard files, raw and aggregate";
}

}  // namespace

TEST(HazardBatch, TheSummaryAndTheReportSayWhatTheHazardsDidAndCost) {
  const fs::path dir = velos::test::fresh_dir("hazard-batch");
  const fs::path scene = hazard_scene_copy(dir);
  auto sim = [&](std::vector<std::string> args) {
    args.insert(args.begin(), VELOS_SIM);
    return run_process(args, dir, 240s);
  };
  const std::vector<std::string> batch{"batch", scene.string(), "--runs", "4", "--cases", "clear,fire,trapped", "--set", "simulation.duration=60"};
  auto with = [&](std::vector<std::string> extra) {
    auto a = batch;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  auto r = sim(with({"--jobs", "2", "--out", (dir / "full").string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("against clear"), std::string::npos) << r.out;
  ASSERT_EQ(sim(with({"--shard", "1/2", "--out", (dir / "s1").string()})).exit_code, 0);
  ASSERT_EQ(sim(with({"--shard", "2/2", "--out", (dir / "s2").string()})).exit_code, 0);
  r = sim({"merge", (dir / "s1").string(), (dir / "s2").string(), "--out", (dir / "merged").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_hazard_files(dir / "full", dir / "merged");

  nlohmann::json s;
  std::ifstream(dir / "full" / "summary.json") >> s;
  EXPECT_EQ(s["hazard_baseline"], "clear") << "the first case in which no hazard happens";
  const auto& clear = s["cases"]["clear"];
  const auto& fire = s["cases"]["fire"]["hazards"];
  const auto& trapped = s["cases"]["trapped"]["hazards"];
  EXPECT_FALSE(clear["hazards"].contains("cost")) << "the baseline is not compared with itself";

  // The fire: the forward corridor from 3 s, everyone rerouted, nobody cut off, the run later
  // than without the fire by more than the 4 s the scene test asserts for one run.
  ASSERT_EQ(fire["zones"].size(), 2u);
  EXPECT_EQ(fire["zones"][0]["zone"], "fwd-corridor");
  EXPECT_EQ(fire["zones"][0]["worst_state"], "impassable");
  EXPECT_DOUBLE_EQ(fire["zones"][0]["unavailable_from_s"].get<double>(), 3.0);
  EXPECT_TRUE(fire["zones"][1]["unavailable_from_s"].is_null()) << "the aft corridor stays open";
  EXPECT_EQ(fire["persons_rerouted_per_run"]["mean"], 40.0);
  EXPECT_EQ(fire["persons_cut_off_per_run"]["max"], 0);
  ASSERT_TRUE(fire.contains("cost"));
  EXPECT_EQ(fire["cost"]["against"], "clear");
  const double delay = fire["cost"]["total_travel_time_mean_s"].get<double>();
  EXPECT_GT(delay, 4.0);
  EXPECT_NEAR(delay, s["cases"]["fire"]["total_travel_time_s"]["mean"].get<double>() - clear["total_travel_time_s"]["mean"].get<double>(), 1e-5);
  EXPECT_EQ(fire["time_lost_per_agent_s"], 0.0) << "a closed zone slows nobody";
  EXPECT_EQ(s["cases"]["fire"]["runs_all_arrived"], 4);

  // Trapped: both exits close at 3 s; all 40 are cut off, none reroutes, none arrives.
  ASSERT_EQ(trapped["rows"].size(), 2u);
  EXPECT_EQ(trapped["persons_cut_off_per_run"]["mean"], 40.0);
  EXPECT_EQ(trapped["persons_cut_off_not_arrived_per_run"]["mean"], 40.0);
  EXPECT_EQ(trapped["persons_rerouted_per_run"]["max"], 0);
  EXPECT_EQ(trapped["cost"]["runs_all_arrived"], 0);
  // Its runs end at the scene's 60 s with everyone aboard: the cost is at least 60 s less clear's
  // mean, a lower bound, never the negative difference of last arrivals (there are none).
  EXPECT_TRUE(trapped["cost"]["lower_bound"].get<bool>());
  EXPECT_NEAR(trapped["cost"]["total_travel_time_mean_s"].get<double>(), 60.0 - clear["total_travel_time_s"]["mean"].get<double>(), 0.06);
  EXPECT_FALSE(fire["cost"]["lower_bound"].get<bool>());
  for (const auto& z : trapped["zones"]) EXPECT_DOUBLE_EQ(z["unavailable_from_s"].get<double>(), 3.0) << z["zone"];
  std::ifstream runs(dir / "full" / "trapped" / "hazard_runs.csv");
  std::string line;
  std::getline(runs, line);
  EXPECT_EQ(line, "run,rerouted,cut_off,cut_off_not_arrived,hazard_time_lost_s");
  std::size_t rows = 0;
  while (std::getline(runs, line)) {
    EXPECT_EQ(line.substr(line.find(',')), ",0,40,40,0.000000") << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4u);

  // The report: the section, the hazard maps, the zones on the rendered deck maps.
  r = sim({"report", (dir / "full").string(), "--no-video"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = slurp(dir / "full" / "report.html");
  ASSERT_NE(html.find("<h2>Hazards</h2>"), std::string::npos);
  EXPECT_NE(html.find("fwd-corridor at 3.0 s (impassable)"), std::string::npos);
  EXPECT_NE(html.find("runs with people left aboard"), std::string::npos) << "the trapped case's cost is flagged";
  EXPECT_NE(html.find("at least +"), std::string::npos);
  EXPECT_NE(html.find("Case fire: the time table as applied"), std::string::npos);
  const fs::path pictures = dir / "full" / "report";
  for (const char* c : {"fire", "trapped"}) {
    EXPECT_TRUE(fs::exists(pictures / (std::string("hazard_map_") + c + ".svg"))) << c;
    EXPECT_TRUE(fs::exists(pictures / (std::string("heat_") + c + ".png"))) << c << ": the zones on the deck's plan";
  }
  EXPECT_FALSE(fs::exists(pictures / "hazard_map_clear.svg")) << "nothing to map where no hazard happened";
  EXPECT_FALSE(fs::exists(pictures / "heat_clear.png"));
  EXPECT_NE(slurp(pictures / "hazard_map_fire.svg").find("fwd-corridor (impassable)"), std::string::npos);
}

// Water slows walkers by the wading law: that time is the hazard's, not the ship's motion's; the
// flooding's list is the ship's motion's (through the inclination model), not a zone's.
TEST(HazardBatch, TimeLostToWaterIsTheHazardsAndToTheListTheMotions) {
  const fs::path dir = velos::test::fresh_dir("hazard-batch-water");
  const fs::path scene = hazard_scene_copy(dir);
  const auto r = run_process({VELOS_SIM, "batch", scene.string(), "--runs", "2", "--cases", "clear,water,flooding", "--out", (dir / "b").string()},
                             dir, 240s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json s;
  std::ifstream(dir / "b" / "summary.json") >> s;
  const auto& water = s["cases"]["water"];
  EXPECT_EQ(water["time_lost_per_agent_s"], 0.0) << "still water: nothing lost to the ship's motion";
  // Each walker wades the 6 m zone at most at 0.643 x 1.4 m/s (the fastest speed of the scene),
  // so it loses at least (1 - 0.643) x 6 / (0.643 x 1.4) = 2.38 s there.
  const double law = 1.0 - 0.417 * 0.3 / 0.35;
  EXPECT_GT(water["hazards"]["time_lost_per_agent_s"].get<double>(), (1.0 - law) * 6.0 / (law * 1.4) - 1e-6);
  EXPECT_GT(water["hazards"]["cost"]["total_travel_time_mean_s"].get<double>(), 0.0);
  const auto& flooding = s["cases"]["flooding"];
  EXPECT_GT(flooding["time_lost_per_agent_s"].get<double>(), 0.0) << "the list slows people through the inclination model";
  EXPECT_EQ(flooding["hazards"]["time_lost_per_agent_s"], 0.0) << "no zone slows anyone";
  EXPECT_TRUE(flooding["hazards"]["flooding"].get<bool>());
}
