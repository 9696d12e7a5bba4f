#pragma once
#include <filesystem>

namespace velos::server {

struct ReportOptions {
  /// Pictures of one run per case (the deck at peak density, the maps on the deck's plan): the
  /// batch's first run of each case is run again for them (or the session's recording is used).
  bool pictures{true};
  bool video{true};  ///< and an H.264 video of that run (report/run_CASE.mp4)
};

/// Writes DIR/report/*.png, *.svg and DIR/report.html for the batch in DIR. Returns the exit status.
int write_report(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace velos::server
