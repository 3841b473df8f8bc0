// The generated message types serialise to CDR and back through Fast DDS's type support, with
// vehicle_id as their key, and the codec (quad/dds/codec.h) carries a truth sample whole.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "Quad.h"
#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"

TEST(Messages, MeasurementRoundTripsThroughCdr) {
  quad_msgs::Measurement m;
  m.vehicle_id(42);
  m.header().step(123456789012ULL);
  m.header().t(123.456);
  m.header().send_time_ns(1700000000123456789LL);
  m.p_W({1.0 / 3.0, -2.0, 3.5});
  m.q_WB({0.8924, 0.0, 0.2588, 0.3696});
  m.w_B({0.1, 0.2, -0.3});
  m.v_W({0.5, 0.0, -0.25});  // a velocity sensor's
  m.fresh(0b1011);           // position, attitude, velocity new; the rate held

  quad_msgs::MeasurementPubSubType type;
  EXPECT_TRUE(type.m_isGetKeyDefined);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  ASSERT_TRUE(type.serialize(&m, &payload));
  quad_msgs::Measurement back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back, m);
  EXPECT_EQ(back.p_W()[0], 1.0 / 3.0);
  EXPECT_EQ(back.fresh(), 0b1011u);
  EXPECT_EQ(back.v_W()[2], -0.25);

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

using namespace quad;

TEST(Messages, TruthCarriesTheStateRotorSpeedsAppliedWrenchAndWind) {
  RigidBodyState x;
  x.p_W = Vec3(1.0 / 3.0, 2.0, -3.0);
  x.v_W = Vec3(0.1, 0.2, 0.3);
  x.Q_WB = Quat{0.8924, Vec3(0.0, 0.2588, 0.3696)};
  x.w_B = Vec3(-1.0, 0.5, 0.25);
  PlantTruth p;
  p.rotor_speeds = Vec4(480.5, 495.0, 510.25, 1.0 / 3.0);
  p.applied = {9.8, Vec3(0.01, -0.02, 0.003)};
  p.wind_W = Vec3(2.0, -0.75, 1e-300);
  const quad_msgs::Truth m = quad::dds::to_truth({7, 42, 0.042}, x, p);

  quad_msgs::TruthPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(const_cast<quad_msgs::Truth*>(&m))());
  ASSERT_TRUE(type.serialize(const_cast<quad_msgs::Truth*>(&m), &payload));
  quad_msgs::Truth back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back.vehicle_id(), 7u);
  const RigidBodyState y = quad::dds::from_truth(back);
  EXPECT_EQ(y.p_W, x.p_W);
  EXPECT_EQ(y.v_W, x.v_W);
  EXPECT_EQ(y.w_B, x.w_B);
  const PlantTruth q = quad::dds::plant_truth_of(back);
  EXPECT_EQ(q.rotor_speeds, p.rotor_speeds);
  EXPECT_EQ(q.applied.thrust, 9.8);
  EXPECT_EQ(q.applied.tau_B, p.applied.tau_B);
  EXPECT_EQ(q.wind_W, p.wind_W);
}
