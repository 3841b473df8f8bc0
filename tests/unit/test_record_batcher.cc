// Which recording samples travel together (quad/runtime/record_batcher.h): groups of 8 of a
// writer's vehicles in the order it meets them, 32 steps of each in a batch, the groups' first
// batches staggered by a step each, and no batch held up by a member that skipped a step.
#include <gtest/gtest.h>

#include <vector>

#include "quad/runtime/record_batcher.h"

namespace {

using quad::dds::kRecordBatch;
using quad::dds::kRecordGroup;
using quad::dds::RecordBatcher;

// The two things the batcher reads of a loop sample.
struct Header {
  unsigned long long k;
  unsigned long long step() const { return k; }
};
struct Sample {
  unsigned id;
  Header h;
  unsigned vehicle_id() const { return id; }
  const Header& header() const { return h; }
};

struct Sent {
  unsigned group;
  std::vector<Sample> samples;
};

struct Batches {
  std::vector<Sent> sent;
  RecordBatcher<Sample> batcher;
  explicit Batches(long last_step)
      : batcher(last_step, [this](unsigned g, std::vector<Sample>& s) {
          sent.push_back({g, s});
        }) {}
  // Steps [from, to) of vehicles [0, n), each step every vehicle in turn (as a writer's loop).
  void steps(unsigned n, long from, long to) {
    for (long k = from; k < to; ++k)
      for (unsigned v = 0; v < n; ++v) batcher.add({v, {static_cast<unsigned long long>(k)}});
  }
};

}  // namespace

TEST(RecordBatcher, AGroupIsEightVehiclesAndABatchTheir32Steps) {
  static_assert(kRecordGroup == 8 && kRecordBatch == 32);
  Batches b(1000);
  b.steps(8, 0, 31);
  EXPECT_TRUE(b.sent.empty());  // 8 x 31 samples: not whole yet
  b.steps(8, 31, 32);
  ASSERT_EQ(b.sent.size(), 1u);  // out with the 256th sample, not a step later
  EXPECT_EQ(b.sent[0].group, 0u);
  ASSERT_EQ(b.sent[0].samples.size(), 8u * 32u);
  for (std::size_t i = 0; i < 256; ++i) {  // in the order they came
    EXPECT_EQ(b.sent[0].samples[i].id, i % 8);
    EXPECT_EQ(b.sent[0].samples[i].h.k, i / 8);
  }
}

TEST(RecordBatcher, TheNinthVehicleBeginsTheNextGroupWhoseFirstBatchIsAStepShorter) {
  Batches b(1000);
  b.steps(17, 0, 64);
  // Group 0: steps 0-31, 32-63. Group 1: 0-30 (31 steps), 31-62. Group 2 (vehicle 16 alone):
  // 0-29 (30 steps), 30-61.
  std::vector<std::pair<unsigned, std::size_t>> got;
  for (const Sent& s : b.sent) got.emplace_back(s.group, s.samples.size());
  const std::vector<std::pair<unsigned, std::size_t>> want{{2, 30}, {1, 248}, {0, 256},
                                                           {2, 32}, {1, 256}, {0, 256}};
  EXPECT_EQ(got, want);
  for (const Sent& s : b.sent)
    for (const Sample& m : s.samples) EXPECT_EQ(m.id / 8, s.group);
  EXPECT_EQ(b.sent[1].samples.back().h.k, 30u);
  EXPECT_EQ(b.batcher.groups(), 3u);
}

TEST(RecordBatcher, AMemberThatSkippedAStepDoesNotHoldTheBatchUp) {
  Batches b(1000);
  for (long k = 0; k < 32; ++k)
    for (unsigned v = 0; v < 2; ++v)
      if (!(v == 1 && k == 5)) b.batcher.add({v, {static_cast<unsigned long long>(k)}});
  EXPECT_TRUE(b.sent.empty());  // 63 of 2 x 32
  b.batcher.add({0, {32}});     // the next batch's first step: the last one is over
  ASSERT_EQ(b.sent.size(), 1u);
  EXPECT_EQ(b.sent[0].samples.size(), 63u);
  EXPECT_EQ(b.sent[0].samples.back().h.k, 31u);
}

TEST(RecordBatcher, TheLastStepGoesOutOnceEveryMemberStillFlyingGaveIt) {
  // Vehicle 2 crashed at step 20 and is done: it never gives step 40; vehicles 0 and 1 do.
  Batches b(40);
  b.steps(3, 0, 20);
  for (long k = 20; k < 40; ++k)
    for (unsigned v = 0; v < 2; ++v) b.batcher.add({v, {static_cast<unsigned long long>(k)}});
  ASSERT_EQ(b.sent.size(), 1u);  // steps 0-31: held up by nobody (the next step sent it)
  EXPECT_EQ(b.sent[0].samples.size(), 3u * 20u + 2u * 12u);
  b.batcher.add({0, {40}});
  EXPECT_EQ(b.sent.size(), 1u);  // vehicle 1 still to give step 40; vehicle 2 is not waited for
  b.batcher.add({1, {40}});
  ASSERT_EQ(b.sent.size(), 2u);  // one batch for the last steps, not one per vehicle
  EXPECT_EQ(b.sent[1].samples.size(), 2u * 9u);  // steps 32-40 of vehicles 0 and 1
}

TEST(RecordBatcher, FlushAllSendsEveryBatchBegunAndNothingTwice) {
  Batches b(1000);
  b.steps(10, 0, 5);
  b.batcher.flush_all();
  ASSERT_EQ(b.sent.size(), 2u);
  EXPECT_EQ(b.sent[0].samples.size(), 8u * 5u);
  EXPECT_EQ(b.sent[1].samples.size(), 2u * 5u);
  b.batcher.flush_all();
  EXPECT_EQ(b.sent.size(), 2u);
}

TEST(RecordBatcher, ABatchNeverHoldsMoreThanItsCapacity) {
  // A writer that gives its vehicles' step many times (a misuse) still sends bounded batches.
  Batches b(1000);
  for (int i = 0; i < 600; ++i) b.batcher.add({static_cast<unsigned>(i % 8), {7}});
  b.batcher.flush_all();
  std::size_t total = 0;
  for (const Sent& s : b.sent) {
    EXPECT_LE(s.samples.size(), b.batcher.capacity());
    total += s.samples.size();
  }
  EXPECT_EQ(total, 600u);
  EXPECT_EQ(b.batcher.capacity(), 256u);
}
