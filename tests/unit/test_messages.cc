// The generated message type serialises to CDR and back through Fast DDS's type support, with
// vehicle_id as its key.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "Quad.h"
#include "QuadPubSubTypes.h"

TEST(Messages, MeasurementRoundTripsThroughCdr) {
  quad_msgs::Measurement m;
  m.vehicle_id(42);
  m.header().step(123456789012ULL);
  m.header().t(123.456);
  m.header().send_time_ns(1700000000123456789LL);
  m.p_W({1.0 / 3.0, -2.0, 3.5});
  m.q_WB({0.8924, 0.0, 0.2588, 0.3696});
  m.w_B({0.1, 0.2, -0.3});

  quad_msgs::MeasurementPubSubType type;
  EXPECT_TRUE(type.m_isGetKeyDefined);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  ASSERT_TRUE(type.serialize(&m, &payload));
  quad_msgs::Measurement back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back, m);
  EXPECT_EQ(back.p_W()[0], 1.0 / 3.0);

  // The key is the vehicle id: equal ids give equal instance handles, different ids differ.
  eprosima::fastrtps::rtps::InstanceHandle_t h1, h2, h3;
  quad_msgs::Measurement other = m;
  other.header().step(1);
  ASSERT_TRUE(type.getKey(&m, &h1));
  ASSERT_TRUE(type.getKey(&other, &h2));
  other.vehicle_id(43);
  ASSERT_TRUE(type.getKey(&other, &h3));
  EXPECT_EQ(h1, h2);
  EXPECT_NE(h1, h3);
}
