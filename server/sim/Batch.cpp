#include "server/sim/Batch.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/analysis/BatchStats.hpp"
#include "common/analysis/ImoSimplified.hpp"
#include "common/math/Random.hpp"
#include "common/scene/ScenarioRun.hpp"
#include "common/scene/SceneError.hpp"
#include "common/scene/SceneLoader.hpp"
#include "server/sim/CaseHazards.hpp"
#include "server/sim/CaseOutputs.hpp"

namespace velos::server {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::uint64_t run_seed(std::uint64_t base_seed, std::uint32_t run) { return derive_seed(base_seed, run); }

namespace {

void write_json(const fs::path& p, const nlohmann::ordered_json& j) {
  std::ofstream f(p, std::ios::binary);
  f << j.dump(2) << '\n';
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

/// `scene_file` and `overrides` let the report run one run of a case again for its pictures.
nlohmann::ordered_json batch_json(const std::string& scene, const std::string& scene_file, const nlohmann::json& overrides,
                                  const std::vector<std::string>& cases, std::uint32_t runs, std::uint64_t base_seed) {
  nlohmann::ordered_json j;
  j["velos_batch"] = 1;
  j["scene"] = scene;
  j["scene_file"] = scene_file;
  j["overrides"] = overrides;
  j["cases"] = cases;
  j["runs_per_case"] = runs;
  j["base_seed"] = base_seed;
  return j;
}

nlohmann::ordered_json simplified_json(const analysis::SimplifiedResult& r) {
  nlohmann::ordered_json j;
  auto r6 = [](double v) { return std::round(v * 1e6) / 1e6; };
  for (const auto& s : r.segments)
    j["segments"].push_back({{"name", s.name}, {"density_p_m2", r6(s.density)}, {"specific_flow_p_m_s", r6(s.specific_flow)},
                             {"speed_m_s", r6(s.speed)}, {"flow_time_s", r6(s.flow_time)}, {"walk_time_s", r6(s.walk_time)},
                             {"congested", s.congested}});
  j["flow_time_s"] = r6(r.flow_time);
  j["walk_time_s"] = r6(r.walk_time);
  j["t_I_s"] = r6(r.t_i);
  j["T_s"] = r6(r.travel_time);
  j["R_s"] = r6(r.response_s);
  j["total_s"] = r6(r.total_s);
  j["met"] = r.met;
  return j;
}

std::string minutes_seconds(double s) {
  const auto whole = static_cast<long>(std::lround(std::max(0.0, s)));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", whole / 60, whole % 60);
  return text;
}

/// Progress on stderr with the time so far and the time left, from the mean pace: a bar on a
/// terminal, else (a log, a scheduler's output file) a line at every tenth of the runs.
class Progress {
 public:
  Progress(bool on, bool terminal, std::size_t total) : on_(on), terminal_(terminal), total_(total), t0_(Clock::now()) {}
  void tick() {
    const std::size_t d = ++done_;
    if (!on_) return;
    const std::size_t tenth = std::max<std::size_t>(1, (total_ + 9) / 10);
    if (!terminal_ && d % tenth != 0 && d != total_) return;
    std::lock_guard lock(mutex_);
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
    const double left = elapsed / static_cast<double>(d) * static_cast<double>(total_ - d);
    if (!terminal_) {
      std::fprintf(stderr, "velos-sim batch: %zu/%zu runs, %s, %s left\n", d, total_, minutes_seconds(elapsed).c_str(),
                   minutes_seconds(left).c_str());
      return;
    }
    const int width = 40;
    const auto filled = static_cast<int>(width * d / std::max<std::size_t>(1, total_));
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu runs, %s, %s left ", filled, "########################################", width - filled, "", d,
                 total_, minutes_seconds(elapsed).c_str(), minutes_seconds(left).c_str());
    if (d == total_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_, terminal_;
  std::size_t total_;
  Clock::time_point t0_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

}  // namespace

int run_batch(const BatchOptions& o) {
  const auto t0 = Clock::now();
  const scene::Scene base = scene::load_scene(o.scene, {}, o.overrides);
  std::vector<std::string> cases = o.cases;
  if (cases.empty() || (cases.size() == 1 && cases[0] == "all")) cases = base.case_names;
  if (cases.empty()) cases = {""};
  const std::uint64_t base_seed = o.base_seed_given ? o.base_seed : base.seed;

  // Load every case first: a bad case stops the batch before anything runs.
  std::vector<scene::Scene> scenes;
  for (const auto& c : cases) scenes.push_back(scene::load_scene(o.scene, c, o.overrides));
  // One world per case and worker: navigation queries are not thread-safe. The motion record
  // is built once per case and shared: the first worker's worlds are built here, the others'
  // by their own workers, while the first already runs.
  const unsigned jobs = std::max(1u, o.jobs);
  std::vector<std::vector<scene::World>> worlds(jobs);
  for (const auto& s : scenes) worlds[0].push_back(scene::build_world(s));

  // This shard's runs: every K-th, from the I-th.
  std::vector<std::pair<std::size_t, std::uint32_t>> work;  // (case, run)
  for (std::size_t c = 0; c < cases.size(); ++c)
    for (std::uint32_t r = 0; r < o.runs; ++r)
      if (r % o.shards == o.shard - 1) work.emplace_back(c, r);

  std::vector<std::vector<IndexedRun>> results(cases.size());
  std::vector<analysis::RunRecord> slots(work.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> agent_steps{0};
  Progress progress(o.progress, o.terminal, work.size());
  std::mutex error_mutex;
  std::string error;
  // How busy the workers were: each one's time in runs (and in building its worlds), and when it
  // found no more work, in s after the first worker began to run.
  std::vector<double> busy_s(jobs, 0.0), idle_from_s(jobs, 0.0);
  const auto runs_start = Clock::now();
  auto worker = [&](unsigned job) {
    if (job > 0) try {
        for (std::size_t c = 0; c < scenes.size(); ++c) worlds[job].push_back(scene::build_world(scenes[c], &worlds[0][c]));
        busy_s[job] = std::chrono::duration<double>(Clock::now() - runs_start).count();
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mutex);
        if (error.empty()) error = e.what();
        return;
      }
    while (true) {
      const std::size_t k = next++;
      if (k >= work.size()) {
        idle_from_s[job] = std::chrono::duration<double>(Clock::now() - runs_start).count();
        return;
      }
      const auto run_start = Clock::now();
      try {
        const auto [c, r] = work[k];
        const std::uint64_t seed = run_seed(base_seed, r);
        scene::Run run = scene::make_run(scenes[c], worlds[job][c], seed);
        analysis::RunObserver observer(scenes[c]);
        scene::run_to_end(scenes[c], run, [&](const crowd::Simulation& sim) { observer.observe(sim); });
        agent_steps += run.sim.tick() * run.sim.crowd().size();
        slots[k] = observer.finish(run.sim, run.group_names, seed, run.motion_offset, run.hazards.get());
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mutex);
        if (error.empty()) error = e.what();
      }
      busy_s[job] += std::chrono::duration<double>(Clock::now() - run_start).count();
      progress.tick();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker, j);
  worker(0);
  for (auto& t : threads) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  for (std::size_t k = 0; k < work.size(); ++k) results[work[k].first].emplace_back(work[k].second, std::move(slots[k]));
  const double run_wall = std::chrono::duration<double>(Clock::now() - t0).count();
  // The workers' share of the wall time spent in runs, from the first run to the last's end; and
  // the tail: from when the first worker found no more work to the end of the last run.
  const double setup_s = std::chrono::duration<double>(runs_start - t0).count();
  const double runs_wall = run_wall - setup_s;
  double busy_sum = 0.0, first_idle = runs_wall;
  for (unsigned j = 0; j < jobs; ++j) {
    busy_sum += busy_s[j];
    first_idle = std::min(first_idle, idle_from_s[j]);
  }
  const double busy = runs_wall > 0 ? busy_sum / (jobs * runs_wall) : 1.0;
  const double tail = runs_wall - first_idle;

  fs::create_directories(o.out);
  auto meta = batch_json(base.name, fs::absolute(base.file).string(), o.overrides, cases, o.runs, base_seed);
  const bool sharded = o.shards > 1;
  if (sharded) meta["shard"] = std::to_string(o.shard).append("/").append(std::to_string(o.shards));
  write_json(o.out / "batch.json", meta);
  if (base.imo_simplified) write_json(o.out / "imo_simplified.json", simplified_json(analysis::simplified_method(*base.imo_simplified)));
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::string name = cases[c].empty() ? "base" : cases[c];
    write_raw_records(o.out / "raw" / name, results[c]);
    write_case_hazards(o.out / "raw" / name / "hazards.json", case_hazards(scenes[c]));
  }
  if (!sharded) write_case_outputs(o.out, base.name, cases);

  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double rate = run_wall > 0 ? static_cast<double>(agent_steps.load()) / run_wall : 0.0;
  {
    std::ofstream log(o.out / "batch.log");
    log << "runs " << work.size() << "\njobs " << o.jobs << "\nwall_s " << wall << "\nagent_steps " << agent_steps.load()
        << "\nagent_steps_per_s " << rate << "\nsetup_s " << setup_s << "\nworkers_busy " << busy << "\ntail_s " << tail << "\n";
  }
  if (o.quiet) return 0;
  std::string which;
  if (sharded) which.append(", shard ").append(std::to_string(o.shard)).append("/").append(std::to_string(o.shards));
  std::printf("velos-sim batch: %zu runs (%zu cases x %u%s) in %.2f s wall with %u jobs: %.3g agent-steps/s\n", work.size(),
              cases.size(), o.runs, which.c_str(), wall, o.jobs, rate);
  std::printf("velos-sim batch: %.2f s to build the worlds, then the runs kept the workers %.0f%% busy (the last %.2f s with "
              "fewer runs than workers)\n",
              setup_s, 100.0 * busy, tail);
  if (!sharded) print_case_summaries(o.out, cases);
  std::printf("velos-sim batch: wrote %s%s\n", o.out.c_str(), sharded ? " (a shard: merge the shards with velos-sim merge)" : "");
  return 0;
}

int merge_batches(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty()) throw std::runtime_error("no shard folders to merge");
  nlohmann::json first;
  std::set<std::string> shard_names;
  std::uint32_t expected_shards = 0;
  for (const auto& dir : shards) {
    std::ifstream f(dir / "batch.json");
    if (!f) throw std::runtime_error((dir / "batch.json").string() + ": cannot be read (is " + dir.string() + " a batch folder?)");
    nlohmann::json j;
    try {
      f >> j;
    } catch (const std::exception& e) {
      throw std::runtime_error((dir / "batch.json").string() + ": not valid JSON: " + e.what());
    }
    const std::string shard = j.value("shard", "1/1");
    const auto slash = shard.find('/');
    const auto count = static_cast<std::uint32_t>(std::stoul(shard.substr(slash + 1)));
    if (!shard_names.insert(shard).second) throw std::runtime_error(dir.string() + ": shard " + shard + " given twice");
    j.erase("shard");
    if (first.is_null()) {
      first = j;
      expected_shards = count;
    } else if (j != first || count != expected_shards) {
      throw std::runtime_error(dir.string() + ": a shard of another batch (scene, cases, runs or seed differ)");
    }
  }
  if (shard_names.size() != expected_shards)
    throw std::runtime_error("got " + std::to_string(shard_names.size()) + " of the " + std::to_string(expected_shards) + " shards");
  const std::vector<std::string> cases = first["cases"].get<std::vector<std::string>>();
  fs::create_directories(out);
  for (const auto& c : cases) {
    const std::string name = c.empty() ? "base" : c;
    std::map<std::uint32_t, analysis::RunRecord> runs;
    for (const auto& dir : shards)
      for (auto& [run, rec] : read_raw_records(dir / "raw" / name))
        if (!runs.emplace(run, std::move(rec)).second) throw std::runtime_error("run " + std::to_string(run) + " of case " + name + " is in two shards");
    if (runs.size() != first["runs_per_case"].get<std::size_t>())
      throw std::runtime_error("case " + name + ": the shards hold " + std::to_string(runs.size()) + " runs, not " + first["runs_per_case"].dump());
    std::vector<IndexedRun> ordered;
    for (auto& [run, rec] : runs) ordered.emplace_back(run, std::move(rec));
    write_raw_records(out / "raw" / name, ordered);
    if (fs::exists(shards.front() / "raw" / name / "hazards.json"))
      fs::copy_file(shards.front() / "raw" / name / "hazards.json", out / "raw" / name / "hazards.json", fs::copy_options::overwrite_existing);
    else
      fs::remove(out / "raw" / name / "hazards.json");
  }
  nlohmann::ordered_json meta = batch_json(first["scene"].get<std::string>(), first.value("scene_file", std::string()),
                                           first.value("overrides", nlohmann::json::array()), cases,
                                           first["runs_per_case"].get<std::uint32_t>(), first["base_seed"].get<std::uint64_t>());
  write_json(out / "batch.json", meta);
  if (fs::exists(shards.front() / "imo_simplified.json"))
    fs::copy_file(shards.front() / "imo_simplified.json", out / "imo_simplified.json", fs::copy_options::overwrite_existing);
  write_case_outputs(out, first["scene"].get<std::string>(), cases);
  print_case_summaries(out, cases);
  std::printf("velos-sim merge: %zu shards into %s\n", shards.size(), out.c_str());
  return 0;
}

}  // namespace velos::server
