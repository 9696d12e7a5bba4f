#include <gtest/gtest.h>

#include <numeric>

#include "client/session/JoiningClient.hpp"

using namespace std::chrono_literals;
using velos::client::join_windows;
using ms = std::chrono::milliseconds;

// The attempts of a join: 2 s, then twice the last, and the last takes what is left, all summing to
// the timeout (velos-client's default is 10 s: 2 + 4 + 4).
TEST(JoinWindows, DoubleAndEndWithTheRest) {
  EXPECT_EQ(join_windows(10s, 2s), (std::vector<ms>{2s, 4s, 4s}));
  EXPECT_EQ(join_windows(14s, 2s), (std::vector<ms>{2s, 4s, 8s}));
  EXPECT_EQ(join_windows(15s, 2s), (std::vector<ms>{2s, 4s, 9s}));
  EXPECT_EQ(join_windows(30s, 2s), (std::vector<ms>{2s, 4s, 8s, 16s}));
}

// A remainder too short for an attempt of its own goes to the last one; a timeout shorter than the
// first window is one attempt of the whole timeout.
TEST(JoinWindows, NoAttemptShorterThanTheFirst) {
  EXPECT_EQ(join_windows(7s, 2s), (std::vector<ms>{2s, 5s}));
  EXPECT_EQ(join_windows(3s, 2s), (std::vector<ms>{3s}));
  EXPECT_EQ(join_windows(1s, 2s), (std::vector<ms>{1s}));
  EXPECT_EQ(join_windows(100ms, 2s), (std::vector<ms>{100ms}));
  EXPECT_TRUE(join_windows(0ms, 2s).empty());
}

TEST(JoinWindows, SumToTheTimeout) {
  for (long total = 1; total < 100000; total += 997) {
    const auto w = join_windows(ms(total), 2s);
    EXPECT_EQ(std::accumulate(w.begin(), w.end(), ms(0)), ms(total)) << total;
  }
}
