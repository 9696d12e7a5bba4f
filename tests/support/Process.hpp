#pragma once
/// Child processes for integration tests: started with posix_spawn, stdout and stderr captured to
/// files, waited for with a bound and killed if they overrun, so every test ends by itself.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace velos::test {

struct ProcessResult {
  int exit_code{-1};      ///< -1 if killed by a signal or on timeout
  bool timed_out{false};
  std::string out;        ///< stdout
  std::string err;        ///< stderr
};

class Process {
 public:
  /// Starts `argv[0]` with `argv`; its output goes to files under `work_dir`.
  Process(const std::vector<std::string>& argv, const std::filesystem::path& work_dir);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  /// Waits for the process to end, killing it after `timeout`.
  ProcessResult wait(std::chrono::milliseconds timeout);
  /// Sends SIGKILL now.
  void kill();
  /// Sends SIGTERM now (a clean stop); wait() then reaps it.
  void terminate();
  /// What it has written to stderr so far.
  [[nodiscard]] std::string err_so_far() const;
  [[nodiscard]] int pid() const { return pid_; }

 private:
  int pid_{-1};
  bool reaped_{false};
  std::filesystem::path out_path_, err_path_;
};

/// Runs to completion with a bound.
ProcessResult run_process(const std::vector<std::string>& argv, const std::filesystem::path& work_dir,
                          std::chrono::milliseconds timeout);

/// A fresh, empty directory for one test under the system temp folder.
std::filesystem::path fresh_dir(const std::string& name);

/// The whole content of a file ("" if it cannot be read).
std::string slurp(const std::filesystem::path& p);

}  // namespace velos::test
