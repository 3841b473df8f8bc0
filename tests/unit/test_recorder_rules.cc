// The recorder's rules without DDS: run.mcap's times of a sample, and when the recorder says
// it hears nothing.
#include <gtest/gtest.h>

#include "recorder_rules.h"

namespace quad {
namespace {

constexpr long long kS = 1'000'000'000LL;

TEST(McapTimes, LockstepLogTimeIsTheSimulationTimeInNanoseconds) {
  const McapTimes times{true, 1};
  // 12.345 s of simulation -> 12 345 000 000 ns, whatever the wall clock says.
  EXPECT_EQ(times.log_time(12.345, 1'700'000'000 * kS), 12'345'000'000ULL);
  EXPECT_EQ(times.log_time(0.001, 5), 1'000'000ULL);  // one 1 ms step: rounded, not truncated
  EXPECT_EQ(times.log_time(-0.5, 5), 0ULL);           // before start: 0, never wrapped around
}

TEST(McapTimes, RealTimeLogTimeIsTheReceiveTimeOnTheWallClock) {
  const McapTimes times{false, 1};
  EXPECT_EQ(times.log_time(12.345, 1'700'000'000 * kS + 7), 1'700'000'000'000'000'007ULL);
}

TEST(McapTimes, PublishTimeIsTheSendStampOrElseTheLogTime) {
  EXPECT_EQ(McapTimes::publish_time(42, 99), 42ULL);
  EXPECT_EQ(McapTimes::publish_time(0, 99), 99ULL);  // a sample without a send stamp
  EXPECT_EQ(McapTimes::publish_time(-3, 99), 99ULL);
}

TEST(McapTimes, DecimationKeepsTheMultiplesOfItsFactor) {
  const McapTimes every{true, 1}, fifth{true, 5};
  for (unsigned long long step = 0; step < 20; ++step) {
    EXPECT_TRUE(every.records(step));
    EXPECT_EQ(fifth.records(step), step % 5 == 0) << step;
  }
}

TEST(CsvAtEnd, AutoWritesLiveUpTo128VehiclesAndAtTheEndAbove) {
  EXPECT_FALSE(csv_at_end("auto", 1, true));
  EXPECT_FALSE(csv_at_end("auto", 128, true));
  EXPECT_TRUE(csv_at_end("auto", 129, true));
  EXPECT_TRUE(csv_at_end("auto", 512, true));
}

TEST(CsvAtEnd, LiveAndEndAreWhatTheySayAndNoMcapMeansLive) {
  EXPECT_FALSE(csv_at_end("live", 512, true));
  EXPECT_TRUE(csv_at_end("end", 1, true));
  EXPECT_FALSE(csv_at_end("auto", 512, false));  // nothing to write them from at the end
  EXPECT_FALSE(csv_at_end("end", 1, false));
}

TEST(SilenceWatch, WarnsAfterFiveSecondsAndEveryTenAfter) {
  const long long t0 = 100 * kS;
  SilenceWatch watch(t0);
  std::vector<double> warned;
  for (long long ms = 0; ms <= 30'000; ms += 100)
    if (const auto s = watch.check(t0 + ms * 1'000'000, 0)) warned.push_back(s->waited_s);
  ASSERT_EQ(warned.size(), 3u);  // at 5, 15 and 25 s
  EXPECT_NEAR(warned[0], 5.0, 1e-9);
  EXPECT_NEAR(warned[1], 15.0, 1e-9);
  EXPECT_NEAR(warned[2], 25.0, 1e-9);
  EXPECT_EQ(watch.notes(), 3);
  EXPECT_EQ(watch.first_truth_s(), -1.0);
}

TEST(SilenceWatch, QuietFromTheFirstTruthOnWhichItTimes) {
  const long long t0 = 100 * kS;
  SilenceWatch watch(t0);
  watch.on_truth(t0 + 2'500'000'000LL);
  watch.on_truth(t0 + 9 * kS);  // later truths do not move it
  EXPECT_DOUBLE_EQ(watch.first_truth_s(), 2.5);
  for (long long s = 0; s <= 60; ++s) EXPECT_FALSE(watch.check(t0 + s * kS, 0)) << s;
  EXPECT_EQ(watch.notes(), 0);
}

TEST(SilenceWatch, MessageNamesWhereItListensAndWhatMatched) {
  const SilenceWatch::Context where{"record_truth", 47, "run-a", false};
  const std::string none = SilenceWatch::Silence{5.0, 0}.message(where);
  EXPECT_NE(none.find("record_truth"), std::string::npos);
  EXPECT_NE(none.find("domain 47"), std::string::npos);
  EXPECT_NE(none.find("'run-a'"), std::string::npos);
  const std::string two = SilenceWatch::Silence{15.0, 2}.message(where);
  EXPECT_NE(two.find("2 writer(s) matched"), std::string::npos);
  EXPECT_EQ(two.find("--localhost-only"), std::string::npos);
  SilenceWatch::Context udp = where;
  udp.udp_off_loopback = true;
  const std::string hinted = SilenceWatch::Silence{5.0, 0}.message(udp);
  EXPECT_NE(hinted.find("--localhost-only"), std::string::npos);
}

}  // namespace
}  // namespace quad
