// A reader's link meter (quad/dds/link_meter.h): samples met in passes of a set, DDS events
// mapped to the vehicles they concern (a deadline miss names an instance, a liveliness loss a
// writer), refusals of the input guard counted per vehicle, and the report in vehicle order.
#include <gtest/gtest.h>

#include <string>

#include "quad/dds/link_meter.h"

namespace {

using quad::dds::LinkMeter;
using Handle = LinkMeter::Handle;

constexpr long long kMs = 1000000;

Handle handle(unsigned char id) {
  Handle h;
  h.value[0] = id;
  return h;
}
const Handle kSetA = handle(1), kSetB = handle(2);          // instances (sample sets)
const Handle kPrimary = handle(11), kStandby = handle(12);  // writers

// One step of a set: every vehicle's sample, sent 1 ms before it came in at t_ms.
void step(LinkMeter& meter, std::initializer_list<unsigned> vehicles, long k, long long t_ms,
          const Handle& instance, const Handle& writer) {
  LinkMeter::Pass pass(meter);
  for (const unsigned v : vehicles) {
    quad::Rejection why{};
    bool first = false;
    if (pass.admit(v, static_cast<unsigned long long>(k), quad::SampleContent{}, &why, &first))
      pass.on_sample(v, k, (t_ms - 1) * kMs, t_ms * kMs, instance, writer);
  }
}

const quad::LinkStats& of(const std::vector<std::pair<unsigned, quad::LinkStats>>& stats,
                          unsigned vehicle) {
  for (const auto& [v, s] : stats)
    if (v == vehicle) return s;
  throw std::runtime_error("no link for vehicle " + std::to_string(vehicle));
}

}  // namespace

TEST(LinkMeter, StatsComeInVehicleOrderWithEachVehiclesSamplesAndLatency) {
  LinkMeter meter;
  for (long k = 0; k < 10; ++k) step(meter, {9, 3, 5}, k, 100 + k, kSetA, kPrimary);
  const auto stats = meter.stats(109 * kMs);
  ASSERT_EQ(stats.size(), 3u);
  EXPECT_EQ(stats[0].first, 3u);
  EXPECT_EQ(stats[1].first, 5u);
  EXPECT_EQ(stats[2].first, 9u);
  for (const auto& [v, s] : stats) {
    EXPECT_EQ(s.samples, 10) << "vehicle " << v;
    EXPECT_DOUBLE_EQ(s.latency_p50_us, 1000.0) << "vehicle " << v;  // sent 1 ms before
    EXPECT_EQ(s.lost, 0) << "vehicle " << v;
  }
}

TEST(LinkMeter, ADeadlineMissCountsOnTheVehiclesWhoseLatestSampleCameInThatInstance) {
  LinkMeter meter;
  step(meter, {0, 1, 2}, 0, 100, kSetA, kPrimary);
  meter.on_deadline_missed(kSetA, 1);
  // Vehicle 2 now comes in another set: a miss of the first set is no longer its.
  step(meter, {0, 1}, 1, 101, kSetA, kPrimary);
  step(meter, {2}, 1, 101, kSetB, kPrimary);
  meter.on_deadline_missed(kSetA, 2);
  const auto stats = meter.stats(101 * kMs);
  EXPECT_EQ(of(stats, 0).deadline_missed, 3);
  EXPECT_EQ(of(stats, 1).deadline_missed, 3);
  EXPECT_EQ(of(stats, 2).deadline_missed, 1);
}

TEST(LinkMeter, ALivelinessLossCountsOnTheVehiclesTheWriterServedLast) {
  LinkMeter meter;
  step(meter, {0, 1}, 0, 100, kSetA, kPrimary);
  step(meter, {1}, 1, 101, kSetB, kStandby);  // vehicle 1 fails over to the standby
  meter.on_liveliness_lost(kPrimary, 1);
  const auto stats = meter.stats(101 * kMs);
  EXPECT_EQ(of(stats, 0).liveliness_lost, 1);
  EXPECT_EQ(of(stats, 1).liveliness_lost, 0);
  EXPECT_EQ(of(stats, 0).writer_changes, 0);
  EXPECT_EQ(of(stats, 1).writer_changes, 1);
}

TEST(LinkMeter, GuardRefusalsAreCountedPerVehicleAndTheFirstOfAKindIsFlagged) {
  LinkMeter meter;
  meter.guard(quad::InputGuardParams{}, {0, 1});  // the scenario has vehicles 0 and 1
  LinkMeter::Pass pass(meter);
  quad::Rejection why{};
  bool first = false;
  EXPECT_TRUE(pass.admit(0, 0, quad::SampleContent{}, &why, &first));
  EXPECT_FALSE(pass.admit(7, 0, quad::SampleContent{}, &why, &first));
  EXPECT_EQ(why, quad::Rejection::UnknownVehicle);
  EXPECT_TRUE(first);
  first = false;
  EXPECT_FALSE(pass.admit(7, 1, quad::SampleContent{}, &why, &first));
  EXPECT_FALSE(first);  // the second of its kind
  quad::SampleContent nan;
  nan.finite = false;
  EXPECT_FALSE(pass.admit(1, 0, nan, &why, &first));
  EXPECT_EQ(why, quad::Rejection::BadNumber);
  EXPECT_TRUE(first);
}

TEST(LinkMeter, AVehicleWhoseEverySampleWasRefusedStillHasItsRefusalsReported) {
  LinkMeter meter;
  meter.guard(quad::InputGuardParams{}, {0});
  step(meter, {0, 7}, 0, 100, kSetA, kPrimary);
  step(meter, {0, 7}, 1, 101, kSetA, kPrimary);
  const auto stats = meter.stats(101 * kMs);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(of(stats, 0).samples, 2);
  EXPECT_EQ(of(stats, 7).samples, 0);
  EXPECT_EQ(of(stats, 7).rejected[quad::Rejection::UnknownVehicle], 2);
}
