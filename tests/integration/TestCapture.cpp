// velos-capture as a user runs it: a run to an MP4 that ffprobe reads, PNG frames, bad input,
// and a live session captured over DDS beside its recording.
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "render/output/Image.hpp"
#include "render/timeline/SourceFiles.hpp"
#include "tests/support/DomainIds.hpp"
#include "tests/support/Process.hpp"

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using velos::test::run_process;

namespace {

struct Probe {
  std::string codec;
  int width{0}, height{0};
  long frames{0};
};

Probe ffprobe(const fs::path& video, const fs::path& work) {
  const auto r = run_process({"/usr/bin/ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                              "stream=codec_name,width,height,nb_read_frames", "-of", "csv=p=0", video.string()},
                             work, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Probe p;
  std::stringstream in(r.out);
  std::string field;
  std::getline(in, p.codec, ',');
  std::getline(in, field, ',');
  p.width = std::atoi(field.c_str());
  std::getline(in, field, ',');
  p.height = std::atoi(field.c_str());
  std::getline(in, field);
  p.frames = std::atol(field.c_str());
  return p;
}

/// Every frame of a video, decoded to RGB by ffmpeg.
std::vector<std::vector<std::uint8_t>> decode(const fs::path& video, int w, int h, const fs::path& work) {
  const fs::path raw = work / (video.stem().string() + ".rgb");
  const auto r = run_process({"/usr/bin/ffmpeg", "-v", "error", "-y", "-i", video.string(), "-f", "rawvideo", "-pix_fmt", "rgb24", raw.string()},
                             work, 120s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream f(raw, std::ios::binary);
  std::vector<std::vector<std::uint8_t>> frames;
  const std::size_t size = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3;
  std::vector<std::uint8_t> buf(size);
  while (f.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(size))) frames.push_back(buf);
  return frames;
}

double last_sample_time(const fs::path& db_file, const char* sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, sql, -1, &s, nullptr);
  double t = -1;
  if (sqlite3_step(s) == SQLITE_ROW) t = sqlite3_column_double(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return t;
}

class Capture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = velos::test::fresh_dir("capture");
    const auto r = run_process({VELOS_SIM, "run", VELOS_SCENE, "--case", "tipping", "--seed", "1", "--out", (dir_ / "run").string()}, dir_, 120s);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static fs::path run_file() { return dir_ / "run" / "trajectories.sqlite"; }
  static inline fs::path dir_;
};

TEST_F(Capture, RunBecomesAnH264VideoWithOneFramePerStepOfSimTime) {
  const fs::path video = dir_ / "run.mp4";
  const auto r = run_process({VELOS_CAPTURE, run_file().string(), "--out", video.string(), "--width", "640", "--height", "360", "--fps", "10"},
                             dir_, 300s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double end = last_sample_time(run_file(), "SELECT max(t) FROM samples;");
  const Probe p = ffprobe(video, dir_);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 360);
  EXPECT_EQ(p.frames, static_cast<long>(std::floor(end * 10 + 1e-6)) + 1) << "frames at 0, 0.1, ... " << end << " s";
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

TEST_F(Capture, PngFramesForASpanAtASpeed) {
  const fs::path folder = dir_ / "frames";
  const auto r = run_process({VELOS_CAPTURE, run_file().string(), "--out", folder.string(), "--width", "320", "--height", "180", "--fps", "5",
                              "--from", "10", "--to", "20", "--speed", "2", "--camera", "top"},
                             dir_, 120s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 10 s of sim time at 2 sim s per video s and 5 fps: 25 frames and the one at 20 s.
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 26u);
  const velos::render::Image first = velos::render::read_png(folder / "frame_000001.png");
  EXPECT_EQ(first.width, 320);
  EXPECT_EQ(first.height, 180);
}

TEST_F(Capture, BadInputIsRefusedWithStatusTwo) {
  const fs::path junk = dir_ / "junk.sqlite";
  std::ofstream(junk) << "not a database";
  auto expect_refused = [&](std::vector<std::string> args, const std::string& says) {
    args.insert(args.begin(), VELOS_CAPTURE);
    const auto r = run_process(args, dir_, 60s);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  expect_refused({junk.string(), "--out", (dir_ / "x.mp4").string()}, "not a run");
  expect_refused({(dir_ / "missing.sqlite").string(), "--out", (dir_ / "x.mp4").string()}, "no such file");
  expect_refused({run_file().string(), "--out", (dir_ / "x.mp4").string(), "--camera", "sideways"}, "no camera 'sideways'");
  expect_refused({run_file().string(), "--out", (dir_ / "x.mp4").string(), "--width", "641"}, "even");
  expect_refused({run_file().string(), "--out", (dir_ / "x.mp4").string(), "--from", "500"}, "no frame");
  expect_refused({"--out", (dir_ / "x.mp4").string()}, "SOURCE");
  expect_refused({run_file().string(), "--out", (dir_ / "x.mp4").string(), "--from", "nan"}, "not a sim time");
}

TEST_F(Capture, ARefusedCaptureLeavesAnEarlierVideoAsItWas) {
  const fs::path video = dir_ / "kept.mp4";
  std::ofstream(video) << "an earlier video";
  const auto r = run_process({VELOS_CAPTURE, run_file().string(), "--out", video.string(), "--from", "500"}, dir_, 60s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::ifstream in(video);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "an earlier video");
  EXPECT_FALSE(fs::exists(video.string() + ".partial"));
}

TEST_F(Capture, DamagedRunFileIsRefusedWithStatusTwo) {
  const fs::path copy = dir_ / "damaged.sqlite";
  fs::copy_file(run_file(), copy, fs::copy_options::overwrite_existing);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(copy.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE agents SET id = -5 WHERE id = 0;", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  const auto r = run_process({VELOS_CAPTURE, copy.string(), "--out", (dir_ / "d.mp4").string()}, dir_, 60s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("agent id -5 out of range"), std::string::npos) << r.err;
}

TEST_F(Capture, LiveSessionAndItsRecordingMakeTheSameVideo) {
  const fs::path rec = dir_ / "session.sqlite";
  const std::string domain = std::to_string(velos::test::domain::kLiveCapture);
  // The server starts when the capture's frame reader matched, at four times real time.
  velos::test::Process server({VELOS_SERVER, VELOS_SCENE, "--case", "tipping", "--domain", domain, "--speed", "4", "--record", rec.string(),
                               "--wait-subscribers", "1", "--wait-timeout", "60"},
                              dir_);
  const fs::path live = dir_ / "live.mp4", replayed = dir_ / "recorded.mp4";
  const auto cap = run_process({VELOS_CAPTURE, "--domain", domain, "--out", live.string(), "--width", "320", "--height", "180", "--fps", "10"},
                               dir_, 120s);
  const auto srv = server.wait(60s);
  ASSERT_EQ(cap.exit_code, 0) << cap.err;
  ASSERT_EQ(srv.exit_code, 0) << srv.err;
  const auto off = run_process({VELOS_CAPTURE, rec.string(), "--out", replayed.string(), "--width", "320", "--height", "180", "--fps", "10"},
                               dir_, 120s);
  ASSERT_EQ(off.exit_code, 0) << off.err;

  const Probe a = ffprobe(live, dir_), b = ffprobe(replayed, dir_);
  const double end = last_sample_time(rec, "SELECT max(t) FROM frames;");
  EXPECT_EQ(b.codec, "h264");
  EXPECT_EQ(b.width, 320);
  EXPECT_EQ(b.height, 180);
  EXPECT_EQ(b.frames, static_cast<long>(std::floor(end * 10 + 1e-6)) + 1) << "the recording's frames end at " << end << " s";
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_GT(a.frames, 500) << "the whole 55 s walk at 10 fps";
  const auto fa = decode(live, 320, 180, dir_), fb = decode(replayed, 320, 180, dir_);
  ASSERT_EQ(fa.size(), fb.size());
  // Live, the ship's state is best effort: a tick whose state was missed takes its neighbour's
  // (one frame away), and H.264 carries such a difference into the frames predicted from it
  // until the next key frame. Measured: the decoded videos identical in 7 of 7 runs (a frame is
  // drawn live only when the session is 0.5 s past it, so that its events are in). A missed or
  // misplaced body, a different roll or HUD costs several levels.
  double worst = 0;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    double sum = 0;
    for (std::size_t k = 0; k < fa[i].size(); ++k) sum += std::abs(int(fa[i][k]) - int(fb[i][k]));
    worst = std::max(worst, sum / double(fa[i].size()));
    if (sum / double(fa[i].size()) > 1.0) ADD_FAILURE() << "frame " << i << " differs by " << sum / double(fa[i].size()) << " levels";
  }
  EXPECT_LT(worst, 1.0) << "mean difference of the worst frame, in 8-bit levels";
  RecordProperty("worst_frame_mean_abs_diff", std::to_string(worst));
  std::printf("live vs recording: %zu frames, worst frame mean |diff| %.3f levels\n", fa.size(), worst);
}

}  // namespace

// A run's hazard zones are drawn as doors that close as the scene's time table says: in the hazard
// example's fire, the forward corridor from 3 s.
TEST(CaptureOfHazards, ARunDrawsItsZoneClosedFromItsTimeTableRow) {
  const fs::path dir = velos::test::fresh_dir("capture-hazard");
  const auto r = run_process({VELOS_SIM, "run", std::string(VELOS_SOURCE_DIR) + "/scenes/hazard-fire", "--case", "fire", "--out", (dir / "run").string()},
                             dir, 120s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const velos::render::LoadedSource src = velos::render::load_source(dir / "run" / "trajectories.sqlite");
  std::size_t zone = src.scene.topology.doors.size();
  for (std::size_t k = 0; k < src.scene.topology.doors.size(); ++k)
    if (src.scene.topology.doors[k].name == "fwd-corridor") zone = k;
  ASSERT_LT(zone, src.scene.topology.doors.size());
  EXPECT_TRUE(src.timeline->at(2.9).doors_open[zone]);
  EXPECT_FALSE(src.timeline->at(3.0).doors_open[zone]);
  EXPECT_FALSE(src.timeline->at(30.0).doors_open[zone]);
}
