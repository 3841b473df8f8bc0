// Node::renew (quad/dds/node.h, Participant::renew_reader) through a real Fast DDS participant
// (UDP only; domain 123, used by no other test): a renewed reader matches its writer again and
// gets the TRANSIENT_LOCAL writer's history once more, then what is written after - what the
// recorder counts on when it renews a feed that stopped delivering. (The Fast DDS stall that
// makes the recorder do so is rare and is not reproduced here.)
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "QuadPubSubTypes.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"
#include "quad/runtime/service.h"

namespace {

using namespace quad;
using namespace quad::dds;
using Clock = std::chrono::steady_clock;

NodeOptions options() {
  NodeOptions o;
  o.participant.domain = 123;
  o.participant.qos_file = std::string(QUAD_BINARY_DIR) + "/bin/quad_qos.xml";
  o.participant.name = "test_reader_renew";
  o.participant.udp_only = true;
  return o;
}

quad_msgs::TruthBatch batch(long first_step) {
  quad_msgs::TruthBatch b;
  b.writer_id(1);
  b.group(0);
  quad_msgs::Truth t;
  t.vehicle_id(0);
  t.header().step(static_cast<unsigned long long>(first_step));
  b.samples().push_back(t);
  return b;
}

template <typename R>
std::vector<long> take(R& reader, std::size_t want) {
  std::vector<long> steps;
  const auto end = Clock::now() + std::chrono::seconds(10);
  while (steps.size() < want && Clock::now() < end) {
    reader.take_each([&](const quad_msgs::TruthBatch& b) {
      steps.push_back(static_cast<long>(b.samples()[0].header().step()));
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return steps;
}

template <typename W, typename R>
bool matched(const W& writer, const R& reader) {
  const auto end = Clock::now() + std::chrono::seconds(10);
  while ((writer.status().matched < 1 || reader.status().matched < 1) && Clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return writer.status().matched == 1 && reader.status().matched == 1;
}

TEST(ReaderRenew, ARenewedReaderGetsTheWritersHistoryAgainThenWhatComesNext) {
  Node node(options());
  const std::string writer_profile = profile(Mode::Lockstep, "record", true);
  const std::string reader_profile = profile(Mode::Lockstep, "record", false);
  auto writer = node.writer<quad_msgs::TruthBatch, quad_msgs::TruthBatchPubSubType>(
      topics::kRecordTruth, writer_profile);
  auto reader = node.reader<quad_msgs::TruthBatch, quad_msgs::TruthBatchPubSubType>(
      topics::kRecordTruth, reader_profile);
  ASSERT_TRUE(matched(writer, reader));
  for (long k : {0L, 32L, 64L}) writer.write(batch(k));
  EXPECT_EQ(take(reader, 3), (std::vector<long>{0, 32, 64}));

  node.renew(reader);
  ASSERT_TRUE(matched(writer, reader));
  EXPECT_EQ(writer.status().matched, 1);  // the old reader is gone, not counted twice
  EXPECT_EQ(take(reader, 3), (std::vector<long>{0, 32, 64}));  // the history, again
  writer.write(batch(96));
  EXPECT_EQ(take(reader, 1), (std::vector<long>{96}));
}

}  // namespace
