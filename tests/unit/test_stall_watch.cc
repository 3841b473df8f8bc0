// The stall watch's memory of its latest stalls (quad/dds/stall_watch.h, RecentStalls): a stall
// noted at `at`, `late` late, took the CPU within [at - late - 1 ms, at]; a time span overlaps
// it or not; only the latest kKept are kept.
#include <gtest/gtest.h>

#include "quad/dds/stall_watch.h"

using quad::dds::RecentStalls;

namespace {
constexpr long long kMs = 1000000;
}

TEST(RecentStalls, ASpanOverlapsAStallFromItsSleepsStartToItsWakeUp) {
  RecentStalls r;
  EXPECT_FALSE(r.overlaps(0, 100 * kMs));  // none noted
  r.note(50 * kMs, 5 * kMs);               // the CPU was away within [44, 50] ms
  EXPECT_TRUE(r.overlaps(40 * kMs, 45 * kMs));
  EXPECT_TRUE(r.overlaps(46 * kMs, 47 * kMs));
  EXPECT_TRUE(r.overlaps(49 * kMs, 60 * kMs));
  EXPECT_FALSE(r.overlaps(30 * kMs, 43 * kMs));  // ends before 44 ms
  EXPECT_FALSE(r.overlaps(51 * kMs, 60 * kMs));  // starts after the wake-up
}

TEST(RecentStalls, EachOfSeveralStallsIsFoundAndTheGapsBetweenThemAreClear) {
  RecentStalls r;
  r.note(10 * kMs, 2 * kMs);  // [7, 10] ms
  r.note(30 * kMs, 3 * kMs);  // [26, 30] ms
  EXPECT_TRUE(r.overlaps(8 * kMs, 9 * kMs));
  EXPECT_FALSE(r.overlaps(11 * kMs, 25 * kMs));
  EXPECT_TRUE(r.overlaps(25 * kMs, 26 * kMs));
}

TEST(RecentStalls, OnlyTheLatestKeptAreRemembered) {
  RecentStalls r;
  // Stall i (0-based) at (i + 1) * 10 ms, 2 ms late: [i * 10 + 7, i * 10 + 10] ms.
  for (long i = 0; i < RecentStalls::kKept + 1; ++i) r.note((i + 1) * 10 * kMs, 2 * kMs);
  EXPECT_FALSE(r.overlaps(8 * kMs, 9 * kMs));   // the first, overwritten
  EXPECT_TRUE(r.overlaps(18 * kMs, 19 * kMs));  // the second, kept
  EXPECT_TRUE(r.overlaps(RecentStalls::kKept * 10 * kMs + 8 * kMs,
                         RecentStalls::kKept * 10 * kMs + 9 * kMs));
}
