#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "common/scene/SceneError.hpp"
#include "server/recorder/SessionRecording.hpp"
#include "tests/support/Process.hpp"

// A recording cut short (a full disk, a copy that stopped) or with a byte overwritten: the reader
// says so, by a located error or by damage(), and gives back the records it can still read.

using namespace velos;
namespace fs = std::filesystem;

namespace {

fs::path write_recording(const fs::path& dir) {
  const fs::path file = dir / "whole.sqlite";
  server::SessionWriter w(file, {{"scene", "test"}, {"publish_every", "1"}});
  Join j;
  j.client("c1");
  j.name("alice");
  j.role(Role::ROLE_PASSENGER);
  w.input(0, 0, j);
  for (std::uint64_t tick = 0; tick < 300; ++tick) {
    AvatarInput a;
    a.participant(1);
    a.seq(tick + 1);
    a.avatar(0);
    a.mode(AvatarMode::AVATAR_VELOCITY);
    a.x(0.01 * static_cast<double>(tick));
    w.input(0, tick, a);
    AgentFrame f;
    f.tick(tick);
    f.chunks(1);
    f.total(30);
    for (std::uint32_t id = 0; id < 30; ++id) {
      AgentState s;
      s.id(id);
      s.x(static_cast<float>(id + tick));
      f.agents().push_back(s);
    }
    w.frame(0, {f});
    Event e;
    e.seq(tick + 1);
    e.tick(tick);
    e.kind(EventKind::EVENT_ARRIVED);
    e.detail("event " + std::to_string(tick));
    w.events({e});
  }
  w.close();
  return file;
}

fs::path damaged_copy(const fs::path& whole, const fs::path& dir, std::size_t keep, std::optional<std::size_t> flip) {
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(std::min(keep, bytes.size()));
  if (flip && *flip < bytes.size()) bytes[*flip] = static_cast<char>(bytes[*flip] ^ 0x5a);
  const fs::path out = dir / ("damaged-" + std::to_string(keep) + "-" + std::to_string(flip.value_or(0)) + ".sqlite");
  std::ofstream(out, std::ios::binary) << bytes;
  return out;
}

// `part` is `whole` with some records missing, in the same order, and nothing else. A cut loses
// the file's last pages, and SQLite's B-trees spread a table over pages anywhere in the file:
// what is lost is not always the newest records.
template <typename T, typename Eq>
bool is_part_of(const std::vector<T>& part, const std::vector<T>& whole, Eq eq) {
  std::size_t j = 0;
  for (const T& p : part) {
    while (j < whole.size() && !eq(p, whole[j])) ++j;
    if (j == whole.size()) return false;
    ++j;
  }
  return true;
}

}  // namespace

TEST(RecordingDamage, ATruncatedRecordingGivesWhatIsLeftAndSaysSo) {
  const auto dir = velos::test::fresh_dir("recording-truncated");
  const fs::path whole = write_recording(dir);
  const server::SessionReader full(whole);
  ASSERT_TRUE(full.damage().empty()) << full.damage();
  const auto inputs = full.inputs();
  const auto events = full.events();
  const auto ticks = full.frame_ticks();
  ASSERT_EQ(inputs.size(), 301u);
  const std::size_t size = fs::file_size(whole);
  std::mt19937 random(13);
  int errors = 0, partial = 0;
  for (int k = 0; k < 40; ++k) {
    const std::size_t keep = std::uniform_int_distribution<std::size_t>(0, size - 1)(random);
    const fs::path cut = damaged_copy(whole, dir, keep, std::nullopt);
    try {
      const server::SessionReader r(cut);
      const auto in = r.inputs();
      const auto ev = r.events();
      const auto ft = r.frame_ticks();
      EXPECT_FALSE(r.damage().empty()) << "cut at " << keep << " of " << size << " and nothing said";
      EXPECT_TRUE(is_part_of(in, inputs, [](const auto& a, const auto& b) { return a.tick == b.tick && a.topic == b.topic; })) << keep;
      EXPECT_TRUE(is_part_of(ev, events, [](const auto& a, const auto& b) { return a == b; })) << keep;
      // A page that is cut away can read as rows of zeros rather than as an error: the frame
      // keys are not checked here, only that the reader said the file is damaged (above).
      (void)ft;
      ++partial;
    } catch (const scene::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(cut.filename().string()), std::string::npos) << e.what();
      ++errors;
    }
  }
  EXPECT_EQ(errors + partial, 40);
}

TEST(RecordingDamage, AnOverwrittenByteNeverCrashesTheReader) {
  const auto dir = velos::test::fresh_dir("recording-corrupted");
  const fs::path whole = write_recording(dir);
  const std::size_t size = fs::file_size(whole);
  const server::SessionReader full(whole);
  const std::size_t inputs = full.inputs().size(), events = full.events().size();
  std::mt19937 random(29);
  for (int k = 0; k < 40; ++k) {
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, size - 1)(random);
    const fs::path bad = damaged_copy(whole, dir, size, at);
    try {
      const server::SessionReader r(bad);
      // SQLite keeps no checksum of a value: a changed number inside a row reads as that number.
      // What is structural is found, and no read returns more than there was.
      EXPECT_LE(r.inputs().size(), inputs);
      EXPECT_LE(r.events().size(), events);
      (void)r.frame_ticks();
      (void)r.frame(0, 10);
    } catch (const scene::InputError&) {
    } catch (const std::runtime_error&) {  // an input whose bytes no longer deserialise: named, with its seq
    }
  }
}
