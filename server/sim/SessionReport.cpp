#include "server/sim/SessionReport.hpp"

#include <cstdio>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/analysis/RunRecord.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "server/report/Report.hpp"
#include "server/session/RecordedRun.hpp"
#include "server/sim/CaseOutputs.hpp"
#include "server/sim/RunRecordFiles.hpp"

namespace velos::server {

namespace fs = std::filesystem;

int write_recording_report(const fs::path& recording, const fs::path& out, const ReportOptions& options) {
  const SessionReader rec(recording);
  const auto host = host_of_recording(rec);
  std::optional<analysis::RunObserver> observer;
  std::uint32_t run = 0;
  RecordedRunHooks hooks;
  hooks.after_inputs = [&](SessionHost& h) {
    h.take_events();
    if (!observer || h.resets() != run) {  // a reset starts the run again: report the last one
      observer.emplace(h.scene());
      run = h.resets();
    }
  };
  hooks.after_step = [&](const SessionHost& h) { observer->observe(h.sim()); };
  if (const std::string problem = run_recorded_inputs(*host, rec.inputs(), hooks); !problem.empty())
    throw std::runtime_error(recording.string() + ": " + problem);

  const std::string case_name = host->scene().case_name.empty() ? "base" : host->scene().case_name;
  fs::create_directories(out);
  {
    nlohmann::ordered_json j;
    j["velos_batch"] = 1;
    j["scene"] = host->scene().name;
    j["cases"] = {host->scene().case_name};
    j["runs_per_case"] = 1;
    j["base_seed"] = host->seed();
    j["session_recording"] = fs::absolute(recording).string();
    std::ofstream(out / "batch.json") << j.dump(2) << '\n';
  }
  std::vector<IndexedRun> runs;
  runs.emplace_back(0, observer->finish(host->sim(), host->group_names(), host->seed(), host->motion_offset()));
  write_raw_records(out / "raw" / case_name, runs);
  write_case_outputs(out, host->scene().name, {host->scene().case_name});
  print_case_summaries(out, {host->scene().case_name});
  std::printf("velos-sim report: the session recorded in %s (%zu participants at the end, %llu ticks) as a batch of one run in %s\n",
              recording.c_str(), host->participants().size(), static_cast<unsigned long long>(host->sim().tick()), out.c_str());
  return write_report(out, options);
}

}  // namespace velos::server
