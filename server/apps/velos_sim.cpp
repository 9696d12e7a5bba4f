// velos-sim: the headless, in-process simulation host (no DDS): single runs, Monte Carlo batches
// with shards, merges, and reports.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/app/CliMain.hpp"
#include "common/hazard/FdsDevices.hpp"
#include "server/export/JuPedSimExport.hpp"
#include "server/report/Report.hpp"
#include "server/sim/SessionReport.hpp"
#include "server/sim/Batch.hpp"
#include "server/sim/RunCommand.hpp"
#include "server/sim/Sweep.hpp"
#include "server/verify/Verify.hpp"

using namespace velos;

int main(int argc, char** argv) {
  CLI::App app{"velos-sim: runs VELOS scenes in-process (no DDS): one run, a Monte Carlo batch, a merge of batch\n"
               "shards, and the report of a batch. SCENE is a scene file or a folder holding scene.yaml.",
               "velos-sim"};
  app.require_subcommand(1);

  server::RunOptions ro;
  CLI::App* run = app.add_subcommand("run", "Run a scene once: DIR/arrivals.csv, DIR/trajectories.sqlite, DIR/summary.json.");
  run->add_option("scene", ro.scene, "Scene file or folder")->required();
  run->add_option("--case", ro.case_name, "Case of the scene (default: the base scene)");
  run->add_option("--seed", ro.seed, "Run seed (default: simulation.seed of the scene)")->each([&](const std::string&) { ro.seed_given = true; });
  run->add_option("--set", ro.overrides, "Override a scene value by its path, KEY=VALUE (repeatable), e.g. --set dt=0.025");
  run->add_option("--out", ro.out, "Output folder")->required();
  run->add_option("--threads", ro.threads, "Threads for the crowd's step (results do not depend on it; default 1)")
      ->check(CLI::Range(1u, 256u));

  server::BatchOptions bo;
  std::string shard;
  std::string cases;
  CLI::App* batch = app.add_subcommand("batch", "Run every case N times (seeds derived from the base seed) and write the batch's\n"
                                                "statistics: arrival curves, travel times, densities, MIIs (docs/outputs.md).");
  batch->add_option("scene", bo.scene, "Scene file or folder")->required();
  batch->add_option("--runs", bo.runs, "Runs per case")->required()->check(CLI::Range(1u, 1000000u));
  batch->add_option("--cases", cases, "Comma-separated case names, or all (default: all)");
  batch->add_option("--jobs", bo.jobs, "Worker threads (default: the number of cores)")->check(CLI::Range(1u, 1024u));
  batch->add_option("--shard", shard, "I/K: run only the I-th of K shares (for a job scheduler); merge them after");
  batch->add_option("--seed", bo.base_seed, "Base seed (default: simulation.seed)")->each([&](const std::string&) { bo.base_seed_given = true; });
  batch->add_option("--set", bo.overrides, "Override a scene value, KEY=VALUE (repeatable)");
  batch->add_option("--out", bo.out, "Output folder")->required();

  std::vector<std::string> merge_in;
  std::string merge_out;
  CLI::App* merge = app.add_subcommand("merge", "Combine batch shards into exactly what one unsharded batch writes.");
  merge->add_option("shards", merge_in, "Shard folders")->required()->expected(1, -1);
  merge->add_option("--out", merge_out, "Output folder")->required();

  server::SweepOptions so;
  std::vector<std::string> sweep_grid;
  std::string sweep_cases;
  CLI::App* sweep = app.add_subcommand("sweep", "Run the cases at every point of a grid of scene values and compare each with a\n"
                                                "baseline case at the same point: OUT/sweep.csv, sweep.json, sweep.md, report/sweep.png|svg.\n"
                                                "E.g. velos-sim sweep scenes/ropax-deck5 --grid ship_motion.hs=1,2,4,6,8 --runs 100 --out S");
  sweep->add_option("scene", so.scene, "Scene file or folder")->required();
  sweep->add_option("--grid", sweep_grid, "KEY=V1,V2,... (repeatable; the points are every combination; the first is the plot's x)")->required();
  sweep->add_option("--cases", sweep_cases, "Comma-separated cases to sweep (default: every case but the baseline)");
  sweep->add_option("--baseline", so.baseline, "The case each ratio is to, run at every point (default: still; '' for none)");
  sweep->add_option("--runs", so.runs, "Runs per case and point (default 100)")->check(CLI::Range(1u, 1000000u));
  sweep->add_option("--jobs", so.jobs, "Worker threads (default: the number of cores)")->check(CLI::Range(1u, 1024u));
  sweep->add_option("--set", so.overrides, "Override a scene value for every point, KEY=VALUE (repeatable)");
  sweep->add_flag("--keep-batches", so.keep_batches, "Keep each point's whole batch folder under OUT/points (else its summary)");
  sweep->add_option("--out", so.out, "Output folder")->required();

  std::string export_run, export_jupedsim;
  CLI::App* exporter = app.add_subcommand("export", "Write a run's trajectories in another tool's format: --jupedsim DIR writes\n"
                                                    "DIR/deck-ID.sqlite per deck, JuPedSim's trajectory format v2 that PedPy and\n"
                                                    "the JuPedSim visualiser read (docs/jupedsim-export.md).");
  exporter->add_option("run", export_run, "Run folder (velos-sim run --out) or its trajectories.sqlite")->required();
  exporter->add_option("--jupedsim", export_jupedsim, "Output folder for the JuPedSim SQLite files")->required();

  server::VerifyOptions vo;
  CLI::App* verify = app.add_subcommand("verify", "Run every verification check (IMO tests 1-11, ship-motion analytic and Rice checks,\n"
                                                  "walking on tilted decks, lanes, the paper's example, a sweep over Hs) and write one\n"
                                                  "report: OUT/verify.html, verify.md, verify.json. Exit status 0 only if all pass.");
  verify->add_option("--out", vo.out, "Output folder (default: verify)");
  verify->add_flag("--quick", vo.quick, "Fewer runs (20 per case, a 3-point sweep of 10): what CI runs");
  verify->add_option("--scene", vo.scene, "The paper's example scene (default: scenes/ropax-deck5 of the source tree)");
  verify->add_option("--tests", vo.tests, "Folder of the verification test programs (default: BUILD/tests next to velos-sim)");
  verify->add_option("--jobs", vo.jobs, "Worker threads (default: the number of cores)")->check(CLI::Range(1u, 1024u));

  std::string report_dir, report_out;
  CLI::App* report = app.add_subcommand("report", "Write plots (PNG, SVG) and report.html for a batch folder, with the IMO "
                                                  "methods; or for a live session recorded by velos-server --record.");
  report->add_option("input", report_dir, "Batch folder, or a session recording (SQLite)")->required()->check(CLI::ExistingPath);
  report->add_option("--out", report_out, "For a recording: the folder to write (default: RECORDING without .sqlite, + -report)");
  server::ReportOptions report_options;
  bool no_pictures = false, no_video = false;
  report->add_flag("--no-pictures", no_pictures, "No rendered pictures or videos (they run each case's first run again)");
  report->add_flag("--no-video", no_video, "Pictures, but no video of each case's run");

  std::string fds_devc, fds_map, fds_out;
  hazard::FdsConversion fds_options;
  double fds_temperature = 0.0;
  CLI::App* from_fds = app.add_subcommand("hazards-from-fds", "Turn FDS device output (CHID_devc.csv) into a hazard time table for a scene's\n"
                                                              "hazards.timeline: each zone of the map at each FDS time, by the worst of its devices\n"
                                                              "(docs/hazards.md, \"From FDS\").");
  from_fds->add_option("devc", fds_devc, "FDS device file, CHID_devc.csv")->required();
  from_fds->add_option("--map", fds_map, "CSV device,zone,quantity (visibility in m, extinction in 1/m, temperature in C)")->required();
  from_fds->add_option("--out", fds_out, "The time table to write (CSV)")->required();
  from_fds->add_option("--impassable-temperature", fds_temperature, "C at or above which a zone is impassable (required with temperature devices)")
      ->check(CLI::Range(-50.0, 2000.0));
  from_fds->add_option("--visibility-constant", fds_options.visibility_constant, "C of S = C/K for extinction devices (default 3, FDS's)")
      ->check(CLI::Range(0.5, 20.0));
  from_fds->add_option("--clear-visibility", fds_options.clear_visibility_m, "m at or above which a zone is passable (default 30, FDS's cap)")
      ->check(CLI::Range(0.1, 1000.0));

  return app::cli_main(app, argc, argv, [&]() -> int {
    if (from_fds->parsed()) {
      if (from_fds->count("--impassable-temperature")) fds_options.impassable_temperature_c = fds_temperature;
      const auto rows = hazard::convert_fds(hazard::read_fds_devices(fds_devc), hazard::read_fds_map(fds_map), fds_map, fds_options);
      std::ofstream out(fds_out, std::ios::binary);
      hazard::write_timeline(out, rows);
      if (!out) throw std::runtime_error("cannot write " + fds_out);
      std::printf("velos-sim hazards-from-fds: %zu rows to %s\n", rows.size(), fds_out.c_str());
      return 0;
    }
    if (run->parsed()) return server::run_once(ro);
    if (batch->parsed()) {
      if (!cases.empty()) {
        std::size_t a = 0;
        while (a <= cases.size()) {
          const auto b = cases.find(',', a);
          bo.cases.push_back(cases.substr(a, b == std::string::npos ? std::string::npos : b - a));
          if (b == std::string::npos) break;
          a = b + 1;
        }
      }
      if (!shard.empty()) {
        unsigned i = 0, k = 0;
        char tail = 0;
        if (std::sscanf(shard.c_str(), "%u/%u%c", &i, &k, &tail) != 2 || k == 0 || i == 0 || i > k)
          throw scene::InputError("--shard " + shard, 0, 0, "not a shard", "I/K with 1 <= I <= K, e.g. 2/4");
        bo.shard = i;
        bo.shards = k;
      }
      if (bo.jobs == 1 && !batch->count("--jobs")) bo.jobs = std::max(1u, std::thread::hardware_concurrency());
      bo.progress = true;
      bo.terminal = isatty(STDERR_FILENO);
      return server::run_batch(bo);
    }
    if (sweep->parsed()) {
      for (const auto& g : sweep_grid) so.grid.push_back(server::parse_sweep_axis(g));
      std::stringstream list(sweep_cases);
      for (std::string c; std::getline(list, c, ',');)
        if (!c.empty()) so.cases.push_back(c);
      if (!sweep->count("--jobs")) so.jobs = std::max(1u, std::thread::hardware_concurrency());
      return server::run_sweep(so);
    }
    if (verify->parsed()) {
      if (!verify->count("--jobs")) vo.jobs = std::max(1u, std::thread::hardware_concurrency());
      return server::run_verify(vo, std::filesystem::canonical("/proc/self/exe"));
    }
    if (exporter->parsed()) {
      for (const auto& f : server::export_jupedsim(export_run, export_jupedsim)) {
        std::printf("velos-sim export: deck %u: %s (%zu frames, %zu rows)\n", static_cast<unsigned>(f.deck), f.file.c_str(), f.frames, f.rows);
        if (!f.from_scene) std::fprintf(stderr, "velos-sim export: warning: deck %u: %s\n", static_cast<unsigned>(f.deck), f.geometry.c_str());
      }
      return 0;
    }
    if (merge->parsed()) {
      std::vector<std::filesystem::path> dirs(merge_in.begin(), merge_in.end());
      return server::merge_batches(dirs, merge_out);
    }
    report_options.pictures = !no_pictures;
    report_options.video = !no_video;
    if (std::filesystem::is_regular_file(report_dir)) {
      std::filesystem::path out = report_out;
      if (out.empty()) out = std::filesystem::path(report_dir).replace_extension("").string() + "-report";
      return server::write_recording_report(report_dir, out, report_options);
    }
    return server::write_report(report_dir, report_options);
  });
}
