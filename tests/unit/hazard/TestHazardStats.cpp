// What a batch keeps of hazards: the statistics over a case's runs (common/analysis/HazardStats.cpp)
// and the raw files that carry them from a shard to a merge (server/sim/RunRecordFiles.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/analysis/BatchStats.hpp"
#include "common/analysis/HazardStats.hpp"
#include "server/sim/CaseHazards.hpp"
#include "server/sim/RunRecordFiles.hpp"
#include "tests/support/Process.hpp"

namespace velos::analysis {
namespace {

namespace fs = std::filesystem;
using hazard::ZoneState;

Arrival arrival(std::uint32_t agent, std::optional<double> t) {
  Arrival a;
  a.agent = agent;
  a.group = "passengers";
  a.t_arrival = t;
  return a;
}

// Two runs of the same time table: in the first, agent 1 is rerouted twice and agent 2 cut off
// (and never arrives); in the second, nobody is cut off and agent 3 is rerouted.
std::vector<RunRecord> two_runs() {
  RunRecord a;
  a.seed = 11;
  a.arrivals = {arrival(0, 30.0), arrival(1, 40.0), arrival(2, std::nullopt), arrival(3, 35.0)};
  a.hazard_rows = {{3.0, "fwd", ZoneState::Impassable, 0.0, false, true, 2, 1, 1}, {8.0, "aft", ZoneState::Slowed, 0.879, true, true, 0, 1, 0}};
  a.hazard_events = {{1, 3.0, 1, Vec2(2.5, 0.5), false}, {2, 3.0, 1, Vec2(14.2, 0.1), true}, {1, 8.0, 1, Vec2(-3.5, -0.5), false}};
  a.hazard_loss[{1, -4, 0}] = 0.25;
  a.hazard_loss[{1, -5, 0}] = 0.75;
  RunRecord b = a;
  b.seed = 12;
  b.arrivals = {arrival(0, 31.0), arrival(1, 41.0), arrival(2, 45.0), arrival(3, 36.0)};
  b.hazard_rows = {{3.0, "fwd", ZoneState::Impassable, 0.0, false, true, 0, 1, 0}, {8.0, "aft", ZoneState::Slowed, 0.879, true, true, 1, 0, 0}};
  b.hazard_events = {{3, 3.0, 1, Vec2(2.7, 0.4), false}};
  b.hazard_loss = {{{1, -4, 0}, 0.5}};
  return {a, b};
}

TEST(HazardStats, CountsEachPersonOnceARunAndWhoWasLeftAboard) {
  const auto runs = two_runs();
  const RunHazardCounts a = hazard_counts(runs[0]);
  EXPECT_EQ(a.rerouted, 1u) << "agent 1's two reroutes are one person";
  EXPECT_EQ(a.cut_off, 1u);
  EXPECT_EQ(a.cut_off_not_arrived, 1u);
  EXPECT_DOUBLE_EQ(a.time_lost, 1.0);
  const RunHazardCounts b = hazard_counts(runs[1]);
  EXPECT_EQ(b.rerouted, 1u);
  EXPECT_EQ(b.cut_off, 0u);
  EXPECT_DOUBLE_EQ(b.time_lost, 0.5);
}

TEST(HazardStats, AveragesTheRowsAndMapsOverTheRuns) {
  const HazardCaseStats s = hazard_case_stats(two_runs());
  ASSERT_EQ(s.rows.size(), 2u) << "the same rows in both runs are one row each";
  EXPECT_EQ(s.rows[0].zone, "fwd");
  EXPECT_EQ(s.rows[0].runs, 2u);
  EXPECT_DOUBLE_EQ(s.rows[0].inside, 1.0);
  EXPECT_DOUBLE_EQ(s.rows[0].rerouted, 1.0);
  EXPECT_DOUBLE_EQ(s.rows[0].cut_off, 0.5);
  EXPECT_TRUE(s.rows[1].avoided);
  EXPECT_DOUBLE_EQ(s.rows[1].inside, 0.5);
  EXPECT_DOUBLE_EQ(s.rerouted_mean, 1.0);
  EXPECT_DOUBLE_EQ(s.cut_off_mean, 0.5);
  EXPECT_EQ(s.cut_off_max, 1u);
  EXPECT_DOUBLE_EQ(s.cut_off_not_arrived_mean, 0.5);
  EXPECT_DOUBLE_EQ(s.time_lost_per_agent, 1.5 / 8.0);
  EXPECT_DOUBLE_EQ((s.loss_per_run.at({1, -4, 0})), 0.375);
  EXPECT_DOUBLE_EQ((s.loss_per_run.at({1, -5, 0})), 0.375);
  EXPECT_DOUBLE_EQ((s.rerouted_per_run.at({1, 2, 0})), 1.0) << "a reroute in cell (2, 0) in each run";
  EXPECT_DOUBLE_EQ((s.rerouted_per_run.at({1, -4, -1})), 0.5);
  EXPECT_DOUBLE_EQ((s.cut_off_per_run.at({1, 14, 0})), 0.5);
  EXPECT_EQ(case_stats(two_runs()).hazards.rows.size(), 2u) << "a case's statistics carry them";
}

TEST(HazardStats, RowsComeByTimeWhateverRunFirstAppliedThem) {
  auto runs = two_runs();
  runs[0].hazard_rows.erase(runs[0].hazard_rows.begin());  // the first run lacks the 3 s row
  const HazardCaseStats s = hazard_case_stats(runs);
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[0].t, 3.0);
  EXPECT_EQ(s.rows[0].runs, 1u);
  EXPECT_EQ(s.rows[1].runs, 2u);
}

TEST(HazardRecords, RoundTripThroughTheRawFilesBitForBit) {
  const fs::path dir = test::fresh_dir("hazard-raw");
  std::vector<server::IndexedRun> runs;
  for (auto& r : two_runs()) runs.emplace_back(static_cast<std::uint32_t>(runs.size()), r);
  runs[1].second.hazard_events[0].at = Vec2(0.1 + 0.2, 1.0 / 3.0);  // no round number
  server::write_raw_records(dir, runs);
  const auto back = server::read_raw_records(dir);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const RunRecord& a = runs[k].second;
    const RunRecord& b = back[k].second;
    ASSERT_EQ(b.hazard_rows.size(), a.hazard_rows.size());
    for (std::size_t i = 0; i < a.hazard_rows.size(); ++i) {
      EXPECT_EQ(b.hazard_rows[i].t, a.hazard_rows[i].t);
      EXPECT_EQ(b.hazard_rows[i].zone, a.hazard_rows[i].zone);
      EXPECT_EQ(b.hazard_rows[i].state, a.hazard_rows[i].state);
      EXPECT_EQ(b.hazard_rows[i].speed_factor, a.hazard_rows[i].speed_factor);
      EXPECT_EQ(b.hazard_rows[i].avoided, a.hazard_rows[i].avoided);
      EXPECT_EQ(b.hazard_rows[i].inside, a.hazard_rows[i].inside);
      EXPECT_EQ(b.hazard_rows[i].rerouted, a.hazard_rows[i].rerouted);
      EXPECT_EQ(b.hazard_rows[i].cut_off, a.hazard_rows[i].cut_off);
    }
    ASSERT_EQ(b.hazard_events.size(), a.hazard_events.size());
    for (std::size_t i = 0; i < a.hazard_events.size(); ++i) {
      EXPECT_EQ(b.hazard_events[i].agent, a.hazard_events[i].agent);
      EXPECT_EQ(b.hazard_events[i].t, a.hazard_events[i].t);
      EXPECT_EQ(b.hazard_events[i].deck, a.hazard_events[i].deck);
      EXPECT_EQ(b.hazard_events[i].at, a.hazard_events[i].at);
      EXPECT_EQ(b.hazard_events[i].cut_off, a.hazard_events[i].cut_off);
    }
    EXPECT_EQ(b.hazard_loss, a.hazard_loss);
  }
}

TEST(HazardRecords, ABatchMadeBeforeHazardsReadsAsNone) {
  const fs::path dir = test::fresh_dir("hazard-raw-old");
  std::vector<server::IndexedRun> runs{{0, two_runs()[0]}};
  server::write_raw_records(dir, runs);
  for (const char* f : {"hazards.csv", "hazard_events.csv", "hazard_loss.csv"}) fs::remove(dir / f);
  const auto back = server::read_raw_records(dir);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].second.hazard_rows.empty());
  EXPECT_TRUE(back[0].second.hazard_events.empty());
  EXPECT_EQ(back[0].second.arrivals.size(), 4u);
}

TEST(HazardRecords, MalformedRowsAreNamedWithTheirLine) {
  const fs::path dir = test::fresh_dir("hazard-raw-bad");
  std::vector<server::IndexedRun> runs{{0, two_runs()[0]}};
  auto expect_refused = [&](const char* file, const std::string& row, const std::string& says) {
    server::write_raw_records(dir, runs);
    std::ofstream(dir / file, std::ios::app) << row << '\n';
    try {
      server::read_raw_records(dir);
      ADD_FAILURE() << file << " with " << row << " was read";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string(file) + ":"), std::string::npos) << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
    }
  };
  expect_refused("hazards.csv", "0,9,fwd,burning,1,0,0,0,0", "'burning' is not a zone state");
  expect_refused("hazards.csv", "0,9,fwd,slowed,1,2,0,0,0", "avoided is 2");
  expect_refused("hazards.csv", "0,9,fwd,slowed,1,0,-1,0,0", "'-1' is not a count");
  expect_refused("hazard_events.csv", "0,1,3,1,0,0,fled", "'fled' is not rerouted or cut_off");
  expect_refused("hazard_events.csv", "7,1,3,1,0,0,rerouted", "run 7 is not in runs.csv");
  expect_refused("hazard_loss.csv", "0,1,2", "3 fields; expected 5");
}

TEST(CaseHazards, WrittenOnlyForASceneWithZonesAndReadBack) {
  const fs::path dir = test::fresh_dir("case-hazards");
  server::CaseHazards h;
  h.zones.push_back({"fwd-corridor", 1, Vec2(13.0, -1.2), Vec2(19.0, 1.2)});
  h.timeline_rows = 1;
  server::write_case_hazards(dir / "hazards.json", h);
  const auto back = server::read_case_hazards(dir / "hazards.json");
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->zones.size(), 1u);
  EXPECT_EQ(back->zones[0].name, "fwd-corridor");
  EXPECT_EQ(back->zones[0].max, Vec2(19.0, 1.2));
  EXPECT_TRUE(back->any());
  server::write_case_hazards(dir / "hazards.json", server::CaseHazards{});
  EXPECT_FALSE(fs::exists(dir / "hazards.json")) << "a scene without zones or flooding has no file";
  EXPECT_FALSE(server::read_case_hazards(dir / "hazards.json").has_value());
  std::ofstream(dir / "hazards.json") << "{\"zones\": 3}";
  EXPECT_THROW(server::read_case_hazards(dir / "hazards.json"), std::runtime_error);
}

}  // namespace
}  // namespace velos::analysis
