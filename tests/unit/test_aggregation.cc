// The live monitor's aggregation: windowed error statistics, link health from step numbers
// and stamps, and the fleet's settled / diverged counts, each against hand arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quad/monitor/fleet_monitor.h"

namespace quad {
namespace {

constexpr long long kMs = 1000000;  // [ns]

TEST(SignalWindow, ConstantSignalHasItsValueAsCurrentRmsAndMax) {
  SignalWindow w(1.0);
  for (int i = 0; i < 1000; ++i) w.add(1e-3 * i, 1.5);
  EXPECT_DOUBLE_EQ(w.current(), 1.5);
  EXPECT_DOUBLE_EQ(w.rms(), 1.5);
  EXPECT_DOUBLE_EQ(w.max(), 1.5);
}

TEST(SignalWindow, RmsOfAlternatingThreeAndFourIsRootOfTwelveAndAHalf) {
  SignalWindow w(10.0);
  for (int i = 0; i < 100; ++i) w.add(1e-3 * i, i % 2 ? 4.0 : 3.0);
  EXPECT_NEAR(w.rms(), std::sqrt((9.0 + 16.0) / 2.0), 1e-12);  // 3.5355...
  EXPECT_DOUBLE_EQ(w.max(), 4.0);
}

TEST(SignalWindow, OldSamplesLeaveTheWindowButNotTheRunMaximum) {
  // 4 m until t = 0.5 s, then 0: at t = 2 s the 1 s window holds only zeros (exactly: no
  // running sum keeps a residue of the transient).
  SignalWindow w(1.0);
  for (int i = 0; i <= 2000; ++i) w.add(1e-3 * i, i <= 500 ? 4.0 : 0.0);
  EXPECT_EQ(w.rms(), 0.0);
  EXPECT_EQ(w.window_max(), 0.0);
  EXPECT_DOUBLE_EQ(w.max(), 4.0);
}

TEST(SignalWindow, NonFiniteValuesAreCountedAndLeaveTheStatisticsAlone) {
  SignalWindow w(1.0);
  w.add(0.0, 2.0);
  w.add(0.001, std::numeric_limits<double>::quiet_NaN());
  w.add(0.002, std::numeric_limits<double>::infinity());
  EXPECT_EQ(w.non_finite(), 2);
  EXPECT_DOUBLE_EQ(w.current(), 2.0);
  EXPECT_DOUBLE_EQ(w.rms(), 2.0);
}

TEST(LinkHealth, LossesAreStepsThatNeverCameAndLateOrRepeatedOnesAreOutOfOrder) {
  LinkHealth l;
  long long t = 0;
  for (long step : {0, 1, 2, 5, 6, 6, 4}) {
    l.on_sample(step, t, t + 100000);
    t += kMs;
  }
  const LinkStats s = l.stats(t);
  EXPECT_EQ(s.samples, 7);
  EXPECT_EQ(s.lost, 1);          // 3 never came; 4 came, late (the gap 2 -> 5 counted both)
  EXPECT_EQ(s.out_of_order, 2);  // the second 6, and 4 after 6
}

TEST(LinkHealth, RateAgeAndLatencyPercentiles) {
  // 100 samples 10 ms apart; sample i took 100 + i us. Sorted latencies 100..199 us:
  // p50 = element floor(0.5 * 99) = 49 -> 149 us, p99 = element floor(0.99 * 99) = 98 -> 198.
  LinkHealth l;
  const long long t0 = 1000 * kMs;
  long long last = 0;
  for (int i = 0; i < 100; ++i) {
    const long long recv = t0 + 10 * kMs * i;
    l.on_sample(i, recv - 1000LL * (100 + i), recv);
    last = recv;
  }
  LinkStats s = l.stats(last);
  EXPECT_DOUBLE_EQ(s.latency_p50_us, 149.0);
  EXPECT_DOUBLE_EQ(s.latency_p99_us, 198.0);
  // The rate counts 50 ms slots (1 s / 20): the last arrival's, 1950-2000 ms, and the 19
  // before it, from 1000 ms, the first arrival, which opens the span: 99 intervals in 0.99 s.
  EXPECT_DOUBLE_EQ(s.rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(s.age_s, 0.0);
  EXPECT_FALSE(s.stale);
  s = l.stats(last + 600 * kMs);  // 0.6 s later: past the 0.5 s stale threshold
  EXPECT_NEAR(s.age_s, 0.6, 1e-9);
  EXPECT_TRUE(s.stale);
  // Now at 2590 ms, in the slot 2550-2600 ms; the 20 slots from 1600 ms hold the 40 arrivals
  // 1600, 1610, ..., 1990 ms: 40 in 0.99 s.
  EXPECT_DOUBLE_EQ(s.rate_hz, 40.0 / 0.99);
}

TEST(LinkHealth, TheLongestGapBetweenArrivalsAndWriterChangesAreKept) {
  LinkHealth l;
  // Arrivals at 0, 2, 4, then 110 ms (a failover), 112 ms: the longest gap is 106 ms.
  for (long long t_ms : {0, 2, 4, 110, 112}) l.on_sample(t_ms / 2, 0, t_ms * kMs);
  l.on_writer_change();
  const LinkStats s = l.stats(112 * kMs);
  EXPECT_NEAR(s.gap_max_s, 0.106, 1e-12);
  EXPECT_EQ(s.writer_changes, 1);
}

TEST(LinkHealth, WindowsHoldTheNewestSamplesOnlyAtAnyRate) {
  // 5 s at 1 kHz: the rate window (1 s) holds 1 000 arrivals; the latency window holds the
  // last 512 samples. Sample i took i us, so the window is
  // 4488..4999 us: p50 = element floor(0.5 * 511) = 255 -> 4743, p99 = element 505 -> 4993.
  LinkHealth l;
  long long last = 0;
  for (int i = 0; i < 5000; ++i) {
    const long long recv = 1000 * kMs + i * kMs;
    l.on_sample(i, recv - 1000LL * i, recv);
    last = recv;
  }
  LinkStats s = l.stats(last);
  // The last arrival at 5999 ms: the 20 slots from 5000 ms hold 5000..5999 ms, 1000 in 0.999 s.
  EXPECT_DOUBLE_EQ(s.rate_hz, 1000.0 / 0.999);
  EXPECT_DOUBLE_EQ(s.latency_p50_us, 4743.0);
  EXPECT_DOUBLE_EQ(s.latency_p99_us, 4993.0);
  // At 10 Hz now: after 2 s only the slow arrivals are in the window.
  for (int i = 0; i < 20; ++i) {
    last += 100 * kMs;
    l.on_sample(5000 + i, last, last);
  }
  s = l.stats(last);  // at 7999 ms: from 7000 ms, 7099, 7199, ..., 7999: 10 in 0.999 s
  EXPECT_DOUBLE_EQ(s.rate_hz, 10.0 / 0.999);
  EXPECT_EQ(s.samples, 5020);
}

TEST(LinkHealth, TheRateFallsToZeroAWindowAfterTheLastArrivalAndComesBackAfterASilence) {
  LinkHealth l;
  for (int i = 0; i < 100; ++i) l.on_sample(i, 0, 1000 * kMs + 10 * kMs * i);  // to 1990 ms
  EXPECT_GT(l.stats(2900 * kMs).rate_hz, 0.0);         // 2900 ms: the slots from 1950 ms count
  EXPECT_DOUBLE_EQ(l.stats(3000 * kMs).rate_hz, 0.0);  // from 2050 ms: none
  // 10 s of silence, then 250 Hz for 2 s: slots left from before are not counted again.
  long long t = 12 * 1000 * kMs;
  for (int i = 0; i < 500; ++i, t += 4 * kMs) l.on_sample(100 + i, 0, t);
  // Last arrival 13996 ms; the slots from 13000 ms hold 13000, 13004, ..., 13996: 250 in 0.996 s.
  EXPECT_DOUBLE_EQ(l.stats(t - 4 * kMs).rate_hz, 250.0 / 0.996);
}

TEST(LinkHealth, DdsEventsAreCounted) {
  LinkHealth l;
  l.on_deadline_missed(3);
  l.on_liveliness_lost();
  const LinkStats s = l.stats(0);
  EXPECT_EQ(s.deadline_missed, 3);
  EXPECT_EQ(s.liveliness_lost, 1);
  EXPECT_EQ(s.age_s, -1.0);  // no sample yet
}

// A sample with the vehicle `offset_m` metres beside its reference, everything else exact.
VehicleSample sample(long k, double offset_m) {
  VehicleSample s;
  s.step = k;
  s.t = 1e-3 * static_cast<double>(k);
  s.truth.p_W = Vec3(1, 2, 3);
  s.truth.v_W = Vec3(0.5, 0, 0);
  s.truth.w_B = Vec3::Zero();
  s.reference = {Vec3(1 + offset_m, 2, 3), Vec3(0.5, 0, 0), Vec3::Zero(), Vec3::Zero()};
  s.estimate.p_hat_W = s.truth.p_W;
  s.estimate.v_hat_W = s.truth.v_W;
  s.estimate.p_hat_dot_W = s.estimate.v_hat_dot_free_W = Vec3::Zero();
  s.setpoint.Q_d = s.truth.Q_WB;
  s.setpoint.thrust = 9.81;
  s.actuator.theta_hat = Vec3(0.01, 0.05, 0.05);
  return s;
}

TEST(FleetMonitor, CountsSettledAndDivergedVehiclesAndTheWorstError) {
  FleetMonitor m;       // 1 s window, err_p tolerance 5 cm
  m.expect_vehicle(3);  // never heard from
  for (long k = 0; k <= 1500; ++k) {
    m.add(0, sample(k, 0.0));  // on its reference for 1.5 s
    m.add(1, sample(k, 1.0));  // 1 m off
  }
  VehicleSample bad = sample(0, 0.0);
  bad.truth.p_W.x() = std::numeric_limits<double>::quiet_NaN();
  m.add(2, bad);
  const Snapshot s = m.snapshot(0);
  ASSERT_EQ(s.vehicles.size(), 4u);
  EXPECT_TRUE(s.vehicles[0].settled);
  EXPECT_FALSE(s.vehicles[1].settled);
  EXPECT_DOUBLE_EQ(s.vehicles[1].err_p.current, 1.0);
  EXPECT_TRUE(s.vehicles[2].diverged);
  EXPECT_FALSE(s.vehicles[3].settled);
  EXPECT_EQ(s.vehicles[3].step, -1);
  EXPECT_EQ(s.fleet.vehicles, 4);
  EXPECT_EQ(s.fleet.settled, 1);
  EXPECT_EQ(s.fleet.diverged, 1);
  EXPECT_DOUBLE_EQ(s.fleet.err_p.current, 1.0);  // the worst vehicle
  // Fleet RMS: sqrt(mean of the vehicles' RMS^2) = sqrt((0 + 1 + 0 + 0) / 4) = 0.5.
  EXPECT_NEAR(s.fleet.err_p.rms, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.vehicles[0].theta_hat[1], 0.05);
}

TEST(FleetMonitor, AVehicleIsNotSettledBeforeAWholeWindowOfSamples) {
  FleetMonitor m;
  for (long k = 0; k <= 500; ++k) m.add(0, sample(k, 0.0));  // 0.5 s < the 1 s window
  EXPECT_FALSE(m.snapshot(0).vehicles[0].settled);
}

// A reader's measured link as it reports it (quad/dds/link_meter.h measures with LinkHealth).
LinkStats reported(long lost, long deadline_missed, double age_s) {
  LinkStats st;
  st.samples = 10;
  st.lost = lost;
  st.deadline_missed = deadline_missed;
  st.age_s = age_s;
  return st;
}

TEST(FleetMonitor, LinkTotalsOverEveryReaderReachTheFleetLine) {
  FleetMonitor m;
  m.report_link("measurement", "observer", 0, reported(2, 0, 0.0), 0);
  m.report_link("measurement", "attitude", 0, reported(1, 0, 0.0), 0);
  m.report_link("actuator", "plant", 1, reported(0, 2, 0.0), 0);
  const Snapshot s = m.snapshot(1 * kMs);
  ASSERT_EQ(s.links.size(), 3u);
  EXPECT_EQ(s.links[0].topic, "actuator");  // by topic, then reader, then vehicle
  EXPECT_EQ(s.links[1].reader, "attitude");
  EXPECT_EQ(s.fleet.lost, 3);  // 2 + 1
  EXPECT_EQ(s.fleet.deadline_missed, 2);
}

TEST(FleetMonitor, ANewReportReplacesTheOldAndReturnsIt) {
  FleetMonitor m;
  EXPECT_EQ(m.report_link("estimate", "position", 3, reported(1, 4, 0.0), 0).deadline_missed, 0);
  EXPECT_EQ(m.report_link("estimate", "position", 3, reported(1, 6, 0.0), 0).deadline_missed, 4);
  EXPECT_EQ(m.snapshot(0).fleet.deadline_missed, 6);  // the latest counts, not a sum
}

TEST(FleetMonitor, ALinkAgesFromItsReportUntilStale) {
  FleetMonitor m;  // stale after 0.5 s
  m.report_link("truth", "plant", 0, reported(0, 0, 0.1), 1000 * kMs);
  // At 1.3 s the last sample is 0.1 + 0.3 = 0.4 s old: fresh; at 1.5 s, 0.6 s: stale (also
  // when the reader itself stopped reporting: it may be the process that died).
  EXPECT_NEAR(m.snapshot(1300 * kMs).links[0].stats.age_s, 0.4, 1e-9);
  EXPECT_EQ(m.snapshot(1300 * kMs).fleet.stale_links, 0);
  EXPECT_EQ(m.snapshot(1500 * kMs).fleet.stale_links, 1);
}

TEST(FleetMonitor, OnceTheRunIsOverSilentLinksAreNotStale) {
  FleetMonitor m;
  m.report_link("truth", "plant", 0, reported(0, 0, 0.0), 0);
  EXPECT_EQ(m.snapshot(10 * 1000 * kMs).fleet.stale_links, 1);        // 10 s of silence
  EXPECT_EQ(m.snapshot(10 * 1000 * kMs, true).fleet.stale_links, 0);  // the run is over
}

TEST(SeriesBuffer, KeepsOnePointPerStepAndTheWholeRunWhenFull) {
  // 1 ms samples, a 20 ms step: 1001 samples over 1 s give 51 points (t = 0, 0.02, ..., 1.0).
  SeriesBuffer b(0.02, 2000);
  for (int i = 0; i <= 1000; ++i) b.add({1e-3 * i});
  EXPECT_EQ(b.points().size(), 51u);
  EXPECT_EQ(b.since(0.5).size(), 25u);  // 0.52 ... 1.0
  // Capacity 10: when the 11th point comes every other one goes and the step doubles.
  SeriesBuffer c(1.0, 10);
  for (int i = 0; i <= 10; ++i) c.add({1.0 * i});
  EXPECT_EQ(c.points().size(), 6u);  // t = 0, 2, 4, 6, 8, 10
  EXPECT_DOUBLE_EQ(c.dt(), 2.0);
  EXPECT_DOUBLE_EQ(c.points().back().t, 10.0);
}

TEST(SeriesBuffer, HoldsRoomForItsCapacityPlusOneWhateverTheRunsLength) {
  // Capacity 10: room for 11 points from the first one on, and still 11 after 1000 points and
  // seven halvings (the thinning is in place; a copy would grow again by doubling).
  SeriesBuffer b(1.0, 10);
  b.add({0.0});
  EXPECT_EQ(b.points().capacity(), 11u);
  for (int i = 1; i <= 1000; ++i) b.add({1.0 * i});
  EXPECT_EQ(b.points().capacity(), 11u);
  EXPECT_LE(b.points().size(), 10u);
  EXPECT_DOUBLE_EQ(b.points().front().t, 0.0);
  EXPECT_DOUBLE_EQ(b.points().back().t, 1000.0 - std::fmod(1000.0, b.dt()));
}

}  // namespace
}  // namespace quad
