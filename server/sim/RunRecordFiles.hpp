#pragma once
/// The raw records of a batch's runs, one folder per case (`raw/CASE/`): runs.csv, arrivals.csv,
/// miis.csv, loss.csv, density.csv, and for hazards hazards.csv, hazard_events.csv and
/// hazard_loss.csv (absent from batches made before them: read as none), each with a `run`
/// column, rows in run order. Numbers are
/// written with 17 significant digits so that reading them back gives the same doubles: a merge
/// of shards computes exactly what one batch computes.
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "common/analysis/RunRecord.hpp"

namespace velos::server {

using IndexedRun = std::pair<std::uint32_t, analysis::RunRecord>;  ///< (run index, its record)

void write_raw_records(const std::filesystem::path& case_dir, const std::vector<IndexedRun>& runs);
/// Throws std::runtime_error naming the file and line on anything malformed.
std::vector<IndexedRun> read_raw_records(const std::filesystem::path& case_dir);

}  // namespace velos::server
