// Sample sets (quad/dds/sample_set.h) through a real Fast DDS participant in this process
// (UDP only, so no shared-memory files are left; domains 120-122, 125 and 126, one per test,
// used by no other test): what a
// Writer gathers goes out at flush(), each vehicle's sample reaches the Reader as its own,
// in the order written; a second sample of a vehicle already gathered sends the first set
// ahead of it; more vehicles than a set holds go out in parts, each vehicle always in its
// own part; a whole part goes out without waiting for flush(); a fleet's parts are two or
// three of at least 15 vehicles up to 191 vehicles; on the wire a step of 3 vehicles is
// one DDS sample; and a writer no reader has matched yet sends nothing, and gives a reader
// that matches later each vehicle's latest sample.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/node.h"
#include "quad/dds/sample_set.h"
#include "quad/dds/topics.h"
#include "quad/runtime/service.h"

namespace {

using namespace quad;
using namespace quad::dds;
using Clock = std::chrono::steady_clock;

quad_msgs::Measurement measurement(unsigned id, long step) {
  RigidBodyState x;
  x.p_W = Vec3(static_cast<double>(id), 0.0, static_cast<double>(step));
  return to_measurement(Stamp{id, step, 0.001 * static_cast<double>(step)}, x);
}

// Waits up to 10 s for the writer and the reader to match.
void wait_matched(const Writer<quad_msgs::Measurement>& writer,
                  const Reader<quad_msgs::Measurement>& reader) {
  const auto end = Clock::now() + std::chrono::seconds(10);
  while ((writer.status().matched < 1 || reader.status().matched < 1) && Clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

// (vehicle, step) of every sample taken within `wait`, in the order taken.
std::vector<std::pair<unsigned, long>> taken(Reader<quad_msgs::Measurement>& reader,
                                             std::chrono::milliseconds wait) {
  std::vector<std::pair<unsigned, long>> got;
  const auto end = Clock::now() + wait;
  while (Clock::now() < end) {
    reader.take_each([&](const quad_msgs::Measurement& m) {
      got.emplace_back(m.vehicle_id(), static_cast<long>(m.header().step()));
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return got;
}

struct Pair {
  Node node;
  Writer<quad_msgs::Measurement> writer;
  Reader<quad_msgs::Measurement> reader;
  explicit Pair(int domain, std::size_t part_vehicles = kSampleSetMax)
      : node(options(domain, part_vehicles)) {
    writer = node.writer<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(Mode::Lockstep, "loop", true));
    reader = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(Mode::Lockstep, "loop", false));
    wait_matched(writer, reader);
  }
  static NodeOptions options(int domain, std::size_t part_vehicles) {
    NodeOptions o;
    o.set_part_vehicles = part_vehicles;
    o.participant.domain = domain;
    o.participant.qos_file = std::string(QUAD_BINARY_DIR) + "/bin/quad_qos.xml";
    o.participant.name = "test_sample_sets";
    o.participant.udp_only = true;
    return o;
  }
  // (part, samples) of every set on the wire after `wait`, as the reader's DDS history holds
  // them (by instance: part 0's sets, then part 1's; each instance in the order written).
  std::vector<std::pair<unsigned, std::size_t>> wire_sets(std::chrono::milliseconds wait) {
    std::this_thread::sleep_for(wait);
    fdds::LoanableSequence<quad_msgs::MeasurementSet> sets;
    fdds::SampleInfoSeq infos;
    std::vector<std::pair<unsigned, std::size_t>> parts;
    if (reader.raw()->take(sets, infos) != 0) return parts;
    for (fdds::LoanableCollection::size_type i = 0; i < sets.length(); ++i)
      if (infos[i].valid_data) parts.emplace_back(sets[i].part(), sets[i].items().size());
    reader.raw()->return_loan(sets, infos);
    return parts;
  }
  std::vector<std::pair<unsigned, long>> take(std::chrono::milliseconds wait) {
    return taken(reader, wait);
  }
};

using Got = std::vector<std::pair<unsigned, long>>;
using Parts = std::vector<std::pair<unsigned, std::size_t>>;

TEST(SampleSets, WhatIsGatheredGoesOutAtFlushOneSamplePerVehicleInOrder) {
  Pair p(120);
  ASSERT_GE(p.writer.status().matched, 1) << "the writer and reader did not match in 10 s";
  for (unsigned id : {2u, 0u, 1u}) p.writer.write(measurement(id, 7));
  EXPECT_EQ(p.take(std::chrono::milliseconds(200)), Got{}) << "sent before flush()";
  p.writer.flush();
  EXPECT_EQ(p.take(std::chrono::milliseconds(300)), (Got{{2, 7}, {0, 7}, {1, 7}}));
  // On the wire that step was one sample: the reader's DDS history got one set (the unpacked
  // reader above counted three samples from it).
  for (unsigned id : {0u, 1u, 2u}) p.writer.write(measurement(id, 8));
  p.writer.flush();
  EXPECT_EQ(p.wire_sets(std::chrono::milliseconds(300)), (Parts{{0, 3}}));
}

TEST(SampleSets, ASecondSampleOfAVehicleSendsTheGatheredOnesFirst) {
  Pair p(121);
  ASSERT_GE(p.writer.status().matched, 1);
  p.writer.write(measurement(0, 1));
  p.writer.write(measurement(1, 1));
  p.writer.write(measurement(0, 2));  // vehicle 0 again: {0@1, 1@1} go out now
  EXPECT_EQ(p.take(std::chrono::milliseconds(300)), (Got{{0, 1}, {1, 1}}));
  p.writer.flush();
  EXPECT_EQ(p.take(std::chrono::milliseconds(300)), (Got{{0, 2}}));
}

TEST(SampleSets, MoreVehiclesThanASetHoldsGoOutInParts) {
  Pair p(122);
  ASSERT_GE(p.writer.status().matched, 1);
  // kSampleSetMax (64) + 6 vehicles: parts 0 (64) and 1 (6), every one delivered once.
  const unsigned n = static_cast<unsigned>(kSampleSetMax) + 6;
  for (unsigned id = 0; id < n; ++id) p.writer.write(measurement(id, 3));
  p.writer.flush();
  const Got got = p.take(std::chrono::milliseconds(500));
  ASSERT_EQ(got.size(), n);
  for (unsigned id = 0; id < n; ++id) EXPECT_EQ(got[id], (std::pair<unsigned, long>{id, 3}));
  // A step flushed in two goes, as its inputs came in (real time): each vehicle stays in its
  // part. A reader's deadline is per part, so vehicles 64..69 alone must come as part 1 (they
  // came as part 0 once, leaving part 1 silent for the rest of the run).
  for (unsigned id = kSampleSetMax; id < n; ++id) p.writer.write(measurement(id, 4));
  p.writer.flush();
  for (unsigned id = 0; id < kSampleSetMax; ++id) p.writer.write(measurement(id, 4));
  p.writer.flush();
  EXPECT_EQ(p.wire_sets(std::chrono::milliseconds(300)), (Parts{{0, 64}, {1, 6}}));
}

TEST(SampleSets, AWholePartGoesOutWithoutWaitingForFlush) {
  Pair p(125, 2);  // parts of 2 vehicles: {0, 1}, {2}
  ASSERT_GE(p.writer.status().matched, 1);
  p.writer.write(measurement(0, 5));
  EXPECT_EQ(p.take(std::chrono::milliseconds(200)), Got{}) << "half a part went out";
  p.writer.write(measurement(1, 5));  // part 0 is whole
  EXPECT_EQ(p.take(std::chrono::milliseconds(300)), (Got{{0, 5}, {1, 5}}));
  p.writer.write(measurement(2, 5));  // part 1 (one vehicle of two) waits for flush()
  EXPECT_EQ(p.take(std::chrono::milliseconds(200)), Got{});
  p.writer.flush();
  EXPECT_EQ(p.take(std::chrono::milliseconds(300)), (Got{{2, 5}}));
  // The next step, flushed at once: the same parts, one set each.
  for (unsigned id : {0u, 1u, 2u}) p.writer.write(measurement(id, 6));
  p.writer.flush();
  EXPECT_EQ(p.wire_sets(std::chrono::milliseconds(300)), (Parts{{0, 2}, {1, 1}}));
}

TEST(SampleSets, AWriterNoReaderMatchedSendsNothingAndGivesALateReaderTheLatest) {
  Node node(Pair::options(126, kSampleSetMax));
  auto writer = node.writer<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
      topics::kMeasurement, profile(Mode::Lockstep, "loop", true));
  ASSERT_EQ(writer.status().matched, 0);
  for (long k = 1; k <= 5; ++k) {
    for (unsigned id : {0u, 1u}) writer.write(measurement(id, k));
    writer.flush();
  }
  // A reader matches. The history is TRANSIENT_LOCAL, so steps 1-5 would reach it had they
  // gone into it; the next resend gives it step 5 of both vehicles, and only that.
  auto reader = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
      topics::kMeasurement, profile(Mode::Lockstep, "loop", false));
  wait_matched(writer, reader);
  ASSERT_GE(writer.status().matched, 1) << "the writer and reader did not match in 10 s";
  writer.resend_to_new_readers();
  EXPECT_EQ(taken(reader, std::chrono::milliseconds(300)), (Got{{0, 5}, {1, 5}}));
  // From then on every write goes out.
  for (unsigned id : {0u, 1u}) writer.write(measurement(id, 6));
  writer.flush();
  EXPECT_EQ(taken(reader, std::chrono::milliseconds(300)), (Got{{0, 6}, {1, 6}}));
}

TEST(SampleSets, InRealTimeAFleetGoesOutInTwoOrThreePartsOfAtLeast15VehiclesUpTo191) {
  // served -> vehicles per part: one part below 32; then served / 16 parts (2 or 3), rounded
  // up; from 192 on, parts of kSampleSetMax (64).
  const auto part = [](std::size_t served) { return set_part_vehicles(served, false); };
  EXPECT_EQ(part(1), 1u);
  EXPECT_EQ(part(8), 8u);
  EXPECT_EQ(part(31), 31u);   // 31 / 16 = 1 part
  EXPECT_EQ(part(32), 16u);   // 2 parts of 16
  EXPECT_EQ(part(47), 24u);   // 2 parts: 24 + 23
  EXPECT_EQ(part(48), 16u);   // 3 parts of 16
  EXPECT_EQ(part(64), 22u);   // 3 parts: 22 + 22 + 20
  EXPECT_EQ(part(128), 43u);  // 43 + 43 + 42
  EXPECT_EQ(part(190), 64u);  // ceil(190 / 3) = 64
  EXPECT_EQ(part(192), 64u);
  EXPECT_EQ(part(512), 64u);  // 8 parts
  for (std::size_t n = 1; n <= 512; ++n) {
    const std::size_t p = part(n), parts = (n + p - 1) / p;
    EXPECT_LE(p, kSampleSetMax) << n;
    if (n < 192 && parts > 1) {
      EXPECT_LE(parts, 3u) << n;
      EXPECT_GE(n - (parts - 1) * p, 15u) << n << ": the last part";
    }
  }
}

TEST(SampleSets, InLockstepAFleetGoesOutInTheFewestParts) {
  // One part up to kSampleSetMax (64) vehicles, then parts of 64: 2 at 128, 8 at 512.
  EXPECT_EQ(set_part_vehicles(1, true), 1u);
  EXPECT_EQ(set_part_vehicles(31, true), 31u);
  EXPECT_EQ(set_part_vehicles(64, true), 64u);
  EXPECT_EQ(set_part_vehicles(65, true), 64u);
  EXPECT_EQ(set_part_vehicles(512, true), 64u);
}

}  // namespace
