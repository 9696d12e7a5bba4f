#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/FuzzBodies.hpp"

// Every input a fuzzer found a bug with (tests/fuzz/regressions/TARGET/), and every seed of the
// corpora (tests/fuzz/corpus/TARGET/), through the fuzz target's own body: each must now be
// handled as the code's contract says (docs/fuzzing.md). Reproducers of bugs reported and not yet
// fixed wait in regressions/TARGET/open/ (a disabled test: --gtest_also_run_disabled_tests); a
// fix moves them up a folder.

namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The files of TARGET's folder under `root`, in name order (none if it has no folder).
std::vector<fs::path> files_of(const fs::path& root, std::string_view target) {
  std::vector<fs::path> files;
  const fs::path dir = root / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Runs every file; the body aborts (a sanitizer) or throws (a broken contract) on a failure.
std::size_t run_all(const fs::path& root, const fs::path& under = {}) {
  std::size_t count = 0;
  for (const auto& target : velos::fuzz::targets())
    for (const auto& file : files_of(root, (fs::path(target.name) / under).string())) {
      SCOPED_TRACE(file.string());
      const auto data = bytes_of(file);
      EXPECT_NO_THROW(target.body(data.data(), data.size()));
      ++count;
    }
  return count;
}

const fs::path kFuzzDir = fs::path(VELOS_SOURCE_DIR) / "tests" / "fuzz";

}  // namespace

TEST(FuzzRegressions, EveryReproducerIsHandled) { run_all(kFuzzDir / "regressions"); }

TEST(FuzzRegressions, DISABLED_OpenReproducersAreHandled) { run_all(kFuzzDir / "regressions", "open"); }

TEST(FuzzRegressions, EverySeedIsHandled) { EXPECT_GT(run_all(kFuzzDir / "corpus"), 20u); }
