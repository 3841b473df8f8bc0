// The dashboard's timeline (quad/monitor/timeline.h) and the series reductions of
// quad/monitor/series_buffer.h: link health over time from cumulative reports, the fleet's
// worst link per role, event marks, and downsampling that keeps the peaks.
#include <gtest/gtest.h>

#include "quad/monitor/series_buffer.h"
#include "quad/monitor/time_buckets.h"
#include "quad/monitor/timeline.h"

namespace quad {
namespace {

LinkStats report(long samples, long lost, double p50, double p99, long deadline = 0) {
  LinkStats s;
  s.samples = samples;
  s.lost = lost;
  s.latency_p50_us = p50;
  s.latency_p99_us = p99;
  s.deadline_missed = deadline;
  return s;
}

TEST(Timeline, ALinksLossIsTheShareOfTheStepsDueSinceItsLastReport) {
  Timeline t;
  t.add_link("estimate", "position-0", 2, 1.0, report(500, 0, 120, 300));
  // Since then 450 came and 50 were lost: 50 / (50 + 450) = 10 %; 3 deadline misses more.
  t.add_link("estimate", "position-0", 2, 2.0, report(950, 50, 20100, 25300, 3));
  const auto links = t.links(2, -1.0);
  ASSERT_EQ(links.size(), 1u);
  ASSERT_EQ(links[0].points.size(), 2u);
  EXPECT_DOUBLE_EQ(links[0].points[0].loss, 0.0);
  EXPECT_DOUBLE_EQ(links[0].points[1].loss, 0.1);
  EXPECT_EQ(links[0].points[1].deadline_missed, 3);
  EXPECT_DOUBLE_EQ(links[0].points[1].p50_us, 20100);
  EXPECT_EQ(t.links(2, 1.0)[0].points.size(), 1u);  // after t = 1 s: the second only
  EXPECT_TRUE(t.links(3, -1.0).empty());
}

TEST(Timeline, TheFleetSeriesOfARoleIsItsWorstVehicleAtEachReport) {
  Timeline t;
  // One process reports vehicles 0 and 1 at t = 1; another process of the role vehicle 2.
  t.add_link("estimate", "position-0", 0, 1.0, report(100, 0, 100, 200, 1));
  t.add_link("estimate", "position-0", 1, 1.0, report(100, 0, 900, 950, 2));
  t.add_link("estimate", "position-1", 2, 1.5, report(100, 0, 300, 400));
  const auto fleet = t.fleet_links(-1.0);
  ASSERT_EQ(fleet.size(), 1u);
  EXPECT_EQ(fleet[0].reader, "position");
  EXPECT_EQ(fleet[0].vehicle, -1);
  ASSERT_EQ(fleet[0].points.size(), 2u);
  // t = 1: max(100, 900) and the misses of both, 1 + 2; t = 1.5: vehicle 1's 900 still the worst.
  EXPECT_DOUBLE_EQ(fleet[0].points[0].p50_us, 900);
  EXPECT_EQ(fleet[0].points[0].deadline_missed, 3);
  EXPECT_DOUBLE_EQ(fleet[0].points[1].p50_us, 900);
  EXPECT_DOUBLE_EQ(fleet[0].points[1].p99_us, 950);
}

TEST(Timeline, MarksAreKeptInTimeOrderWithTheirKind) {
  Timeline t;
  t.add_mark(2.0, "faults",
             "faults in force (version 2, seed 1): estimate -> position: delay 20 ms");
  t.add_mark(1.0, "plant_status", "vehicle 0: failsafe level (last actuator command 0.2 s old)");
  t.add_mark(3.0, "estimate", "vehicle 1 at position-0: writer lost liveliness (total 1)");
  t.add_mark(3.5, "process_ready", "process ready: observer-0");
  const auto m = t.marks(-1.0);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].kind, "failsafe");
  EXPECT_EQ(m[1].kind, "fault");
  EXPECT_EQ(m[2].kind, "liveliness");
  EXPECT_EQ(m[3].kind, "process");
  EXPECT_EQ(t.marks(2.0).size(), 2u);
}

TEST(Timeline, ALinksPointsStayBoundedAndCoverTheWholeRun) {
  Timeline t(100);
  for (int i = 0; i < 1000; ++i)
    t.add_link("actuator", "plant", 0, 1.0 * i, report(10 * i, 0, 1, 2));
  const auto p = t.links(0, -1.0)[0].points;  // a copy: links() returns a temporary
  EXPECT_LE(p.size(), 100u);
  EXPECT_DOUBLE_EQ(p.front().t, 0.0);
  EXPECT_DOUBLE_EQ(p.back().t, 999.0);
}

TEST(Timeline, ALinksPointsHoldTheirCapPlusOneWhateverTheRunsLength) {
  // One link and its role's fleet series, cap 100: 2 x 101 points of 48 bytes, after 50
  // reports as after 10 000 (the thinning keeps the room it was given).
  static_assert(sizeof(LinkPoint) == 48);
  Timeline t(100);
  for (int i = 0; i < 50; ++i) t.add_link("actuator", "plant", 0, 1.0 * i, report(10 * i, 0, 1, 2));
  EXPECT_EQ(t.point_bytes(), 2u * 101u * 48u);
  for (int i = 50; i < 10000; ++i)
    t.add_link("actuator", "plant", 0, 1.0 * i, report(10 * i, 0, 1, 2));
  EXPECT_EQ(t.point_bytes(), 2u * 101u * 48u);
  t.add_link("actuator", "plant", 1, 0.0, report(1, 0, 1, 2));  // a second vehicle's link
  EXPECT_EQ(t.point_bytes(), 3u * 101u * 48u);
}

TEST(RoleOf, DropsTheProcessNumberOnly) {
  EXPECT_EQ(role_of("position-3"), "position");
  EXPECT_EQ(role_of("observer-12"), "observer");
  EXPECT_EQ(role_of("plant"), "plant");
  EXPECT_EQ(role_of("my-observer"), "my-observer");
  EXPECT_EQ(role_of("x-"), "x-");
}

TEST(TimeBuckets, SplitTheSpanEvenlyWithItsEndInTheLast) {
  const TimeBuckets b(10.0, 20.0, 4);  // [10, 12.5) [12.5, 15) [15, 17.5) [17.5, 20]
  EXPECT_EQ(b.of(10.0), 0u);
  EXPECT_EQ(b.of(12.49), 0u);
  EXPECT_EQ(b.of(12.5), 1u);
  EXPECT_EQ(b.of(19.99), 3u);
  EXPECT_EQ(b.of(20.0), 3u);
  EXPECT_EQ(b.of(5.0), 0u);   // before the span: the first
  EXPECT_EQ(b.of(25.0), 3u);  // after it: the last
  EXPECT_EQ(TimeBuckets(3.0, 3.0, 4).of(3.0), 0u);
}

TEST(Downsample, KeepsEachBucketsPeakAndSumsItsCounts) {
  std::vector<LinkPoint> in;
  for (int i = 0; i < 10; ++i) in.push_back({1.0 * i, 100.0 + i, 200.0, 0.0, 1, 0});
  in[3].p99_us = 9000;                 // a spike
  const auto out = downsample(in, 2);  // [0, 4.5) and [4.5, 9]
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].t, 4.0);  // the bucket's last time
  EXPECT_DOUBLE_EQ(out[0].p99_us, 9000);
  EXPECT_DOUBLE_EQ(out[0].p50_us, 104);
  EXPECT_EQ(out[0].deadline_missed, 5);
  EXPECT_EQ(out[1].deadline_missed, 5);
  EXPECT_EQ(downsample(in, 0).size(), 10u);
  EXPECT_EQ(downsample(in, 50).size(), 10u);
}

TEST(Decimate, KeepsTheHighestErrorsAndTheLastPositionOfEachBucket) {
  std::vector<SeriesPoint> in(4);
  for (int i = 0; i < 4; ++i) {
    in[i].t = i;
    in[i].err_p = 1.0;
    in[i].x = 10.0 * i;
  }
  in[0].err_p = 7.0;
  const auto out = decimate(in, 2);  // {0, 1} and {2, 3}
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].t, 1.0);
  EXPECT_DOUBLE_EQ(out[0].err_p, 7.0);
  EXPECT_DOUBLE_EQ(out[0].x, 10.0);
  EXPECT_DOUBLE_EQ(out[1].x, 30.0);
}

TEST(FleetEnvelope, IsTheHighestAndTheMedianOverTheVehicles) {
  // Three vehicles, one point each in the same bucket: errors 1, 2, 9 -> highest 9, median 2.
  std::vector<SeriesPoint> a(1), b(1), c(1);
  a[0].err_p = 1;
  b[0].err_p = 2;
  c[0].err_p = 9;
  a[0].err_p_obs = b[0].err_p_obs = c[0].err_p_obs = 0.5;
  const auto e = fleet_envelope({&a, &b, &c}, 10);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].err_p_max, 9);
  EXPECT_DOUBLE_EQ(e[0].err_p_median, 2);
  EXPECT_DOUBLE_EQ(e[0].err_p_obs_median, 0.5);
  EXPECT_EQ(e[0].vehicles, 3);
  // Four: the median is the mean of the middle two, (2 + 3) / 2.
  std::vector<SeriesPoint> d(1);
  d[0].err_p = 3;
  EXPECT_DOUBLE_EQ(fleet_envelope({&a, &b, &c, &d}, 10)[0].err_p_median, 2.5);
  EXPECT_TRUE(fleet_envelope({}, 10).empty());
}

}  // namespace
}  // namespace quad
