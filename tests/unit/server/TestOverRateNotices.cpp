#include <gtest/gtest.h>

#include "idl/transport/RefusedNotice.hpp"
#include "server/dds/OverRateNotices.hpp"

using namespace std::chrono_literals;
using velos::server::OverRateNotices;
using velos::server::Rejection;
using velos::transport::refused_count;

namespace {
std::uint64_t told(const std::vector<Rejection>& r) {
  std::uint64_t n = 0;
  for (const auto& x : r) n += refused_count(x.why);
  return n;
}
}  // namespace

// A flood of refusals is one rejection at once and one a second after, and together they count
// every refused input.
TEST(OverRateNotices, OneNoticeASecondCountingEveryRefusal) {
  OverRateNotices notices(60.0);
  const auto t0 = OverRateNotices::Clock::time_point{} + 100s;
  std::vector<Rejection> out;
  for (int k = 0; k < 940; ++k) notices.refused(7, "velos/avatar", t0 + k * 1ms, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].participant, 7u);
  EXPECT_EQ(out[0].topic, "velos/avatar");
  EXPECT_EQ(out[0].why, "more than 60 inputs per s: 1 refused");
  notices.due(t0 + 999ms, out);
  EXPECT_EQ(out.size(), 1u) << "not before its second";
  notices.due(t0 + 1s, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].why, "more than 60 inputs per s: 939 refused since the last notice");
  EXPECT_EQ(told(out), 940u);
  notices.due(t0 + 5s, out);  // nothing left: nothing told, and the tally is forgotten
  EXPECT_EQ(out.size(), 2u);
  notices.refused(7, "velos/avatar", t0 + 6s, out);  // after a quiet second, told at once again
  EXPECT_EQ(out.size(), 3u);
}

TEST(OverRateNotices, ParticipantsAndTopicsAreToldApartAndTheRestAtTheEnd) {
  OverRateNotices notices(60.0);
  const auto t0 = OverRateNotices::Clock::time_point{} + 100s;
  std::vector<Rejection> out;
  for (int k = 0; k < 5; ++k) {
    notices.refused(1, "velos/avatar", t0, out);
    notices.refused(2, "velos/avatar", t0, out);
    notices.refused(1, "velos/crew", t0, out);
  }
  EXPECT_EQ(out.size(), 3u);
  notices.flush(out);
  EXPECT_EQ(out.size(), 6u);
  EXPECT_EQ(told(out), 15u);
}

TEST(RefusedNotice, CountReadsBackWhatTheNoticeSays) {
  EXPECT_EQ(refused_count(velos::transport::refused_notice(60, 1)), 1u);
  EXPECT_EQ(refused_count(velos::transport::refused_notice(60, 123456)), 123456u);
  EXPECT_EQ(refused_count("only a designer may control the session"), 1u);
  EXPECT_EQ(refused_count("x: many refused"), 1u);
  EXPECT_EQ(refused_count(": refused"), 1u);
  EXPECT_EQ(refused_count("a: 99999999999999999999999 refused"), 1u);
}
