// A batch's bytes, kept and cut (quad/dds/batch_cdr.h): KeepCdr's samples hold the payload they
// were deserialized from, and BatchCdr cuts from it each sample's message exactly as the
// sample's own type support serializes it alone, for every recorded type, at both alignments
// (the first sample follows the batch's 12 bytes of key and length, at 4 mod 8):
// Truth (224 bytes) and Estimate (176) keep theirs from one sample to the next, Measurement
// (140 alone, 136 after one), AttitudeSetpoint (196) and Actuator (92) alternate. A payload the
// cut does not expect (big-endian, cut short, a count that is not the samples') is refused.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "QuadPubSubTypes.h"
#include "quad/dds/batch_cdr.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
using Bytes = std::vector<std::uint8_t>;
using quad::dds::BatchCdr;
using quad::dds::KeepCdr;
using quad::dds::WithCdr;

// What the type support puts on the wire for `m` (a fresh buffer: its padding is zeros).
template <typename PubSub, typename T>
Bytes serialized(T& m) {
  PubSub support;
  SerializedPayload_t payload(support.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(support.serialize(&m, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

// Every field that can tell one sample from the next set from its step k: the header, the
// first double after it, and the trailing 4-byte field where the type has one.
template <typename Msg>
Msg sample(unsigned id, unsigned long long k) {
  Msg m;
  m.vehicle_id(id);
  m.header().step(k);
  m.header().t(0.002 * static_cast<double>(k));
  m.header().send_time_ns(1'000'000'007LL * static_cast<long long>(k) + 3);
  return m;
}

template <typename Msg, typename MsgPubSub, typename Batch, typename BatchPubSub, typename Fill>
void cuts_every_sample_as_its_type_serializes_it_alone(Fill fill) {
  for (std::size_t n : {1u, 2u, 3u, 32u, 256u}) {  // 256: a full group's batch
    Batch b;
    b.writer_id(0xA5C3E1F7u);
    b.group(3);
    for (std::size_t k = 0; k < n; ++k) {
      // A group's vehicles 24-31, step by step.
      Msg m = sample<Msg>(24 + static_cast<unsigned>(k % 8), 100 + k / 8);
      fill(m, k);
      b.samples().push_back(m);
    }
    const Bytes wire = serialized<BatchPubSub>(b);
    // Kept: the payload's bytes beside the batch deserialized from them.
    KeepCdr<BatchPubSub> keep;
    void* data = keep.createData();
    SerializedPayload_t payload(static_cast<std::uint32_t>(wire.size()));
    std::copy(wire.begin(), wire.end(), payload.data);
    payload.length = static_cast<std::uint32_t>(wire.size());
    ASSERT_TRUE(keep.deserialize(&payload, data));
    const auto& got = *static_cast<const WithCdr<Batch>*>(static_cast<Batch*>(data));
    EXPECT_EQ(got.cdr, wire);
    ASSERT_EQ(got.samples().size(), n);
    // Cut: each equal to the sample serialized alone.
    BatchCdr<Msg> cut(got.cdr, got.samples());
    Bytes one;
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_TRUE(cut.sample(k, one)) << n << " samples, sample " << k;
      Msg alone = b.samples()[k];
      EXPECT_EQ(one, serialized<MsgPubSub>(alone)) << n << " samples, sample " << k;
    }
    EXPECT_FALSE(cut.sample(n, one));  // past the last
    keep.deleteData(data);
  }
}

}  // namespace

TEST(BatchCdr, CutsEachMeasurementAsItsTypeSerializesItAloneAtBothAlignments) {
  // 140 bytes alone: the second sample of a batch starts at 4 mod 8.
  cuts_every_sample_as_its_type_serializes_it_alone<
      quad_msgs::Measurement, quad_msgs::MeasurementPubSubType, quad_msgs::MeasurementBatch,
      quad_msgs::MeasurementBatchPubSubType>([](quad_msgs::Measurement& m, std::size_t k) {
    m.p_W()[0] = 1.5 + static_cast<double>(k);
    m.fresh(static_cast<std::uint32_t>(k % 8));
  });
}

TEST(BatchCdr, CutsEachTruthEstimateSetpointAndActuator) {
  cuts_every_sample_as_its_type_serializes_it_alone<quad_msgs::Truth, quad_msgs::TruthPubSubType,
                                                    quad_msgs::TruthBatch,
                                                    quad_msgs::TruthBatchPubSubType>(
      [](quad_msgs::Truth& m, std::size_t k) { m.wind_W()[2] = -0.25 * static_cast<double>(k); });
  cuts_every_sample_as_its_type_serializes_it_alone<
      quad_msgs::Estimate, quad_msgs::EstimatePubSubType, quad_msgs::EstimateBatch,
      quad_msgs::EstimateBatchPubSubType>([](quad_msgs::Estimate& m, std::size_t k) {
    m.p_tilde_W()[1] = 1e-6 * static_cast<double>(k);
  });
  cuts_every_sample_as_its_type_serializes_it_alone<
      quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointPubSubType,
      quad_msgs::AttitudeSetpointBatch, quad_msgs::AttitudeSetpointBatchPubSubType>(
      [](quad_msgs::AttitudeSetpoint& m, std::size_t k) {
        m.thrust(9.8 + static_cast<double>(k));
        m.flags(static_cast<std::uint32_t>(k % 5));
      });
  cuts_every_sample_as_its_type_serializes_it_alone<
      quad_msgs::Actuator, quad_msgs::ActuatorPubSubType, quad_msgs::ActuatorBatch,
      quad_msgs::ActuatorBatchPubSubType>([](quad_msgs::Actuator& m, std::size_t k) {
    m.tau_B()[2] = 0.001 * static_cast<double>(k);
    m.strength(k % 2 ? 10u : 5u);
  });
}

TEST(BatchCdr, RefusesAPayloadItDoesNotExpect) {
  quad_msgs::MeasurementBatch b;
  b.writer_id(7);
  b.group(1);
  for (unsigned long long k = 0; k < 3; ++k)
    b.samples().push_back(sample<quad_msgs::Measurement>(1, k));
  const Bytes wire = serialized<quad_msgs::MeasurementBatchPubSubType>(b);
  Bytes one;
  Bytes big_endian = wire;
  big_endian[1] = 0;  // encapsulation CDR_BE
  EXPECT_FALSE(BatchCdr<quad_msgs::Measurement>(big_endian, b.samples()).sample(0, one));
  Bytes short_one(wire.begin(), wire.end() - 8);  // the last sample cut short
  BatchCdr<quad_msgs::Measurement> cut(short_one, b.samples());
  EXPECT_TRUE(cut.sample(0, one));
  EXPECT_TRUE(cut.sample(1, one));
  EXPECT_FALSE(cut.sample(2, one));
  std::vector<quad_msgs::Measurement> two(b.samples().begin(), b.samples().begin() + 2);
  EXPECT_FALSE(BatchCdr<quad_msgs::Measurement>(wire, two).sample(0, one));  // count 3, not 2
  BatchCdr<quad_msgs::Measurement> out_of_order(wire, b.samples());
  EXPECT_FALSE(out_of_order.sample(1, one));  // samples are cut in order
}
