#pragma once
/// The report of a recorded live session: its inputs applied again to get the run's record (the
/// same arrivals, MIIs, densities a batch run gives), written as a batch folder of one run, and
/// reported like any batch.
#include <filesystem>

#include "server/report/Report.hpp"

namespace velos::server {

/// Writes `out` (a batch folder: batch.json, raw/CASE, the case outputs) for the session recorded
/// in `recording`, then its report. The run is the session's last (after its last reset). Returns
/// the exit status; throws std::runtime_error for a file that is not a recording.
int write_recording_report(const std::filesystem::path& recording, const std::filesystem::path& out, const ReportOptions& options = {});

}  // namespace velos::server
