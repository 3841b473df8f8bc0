// What the readers see of a sample before the input guard decides (quad/dds/sample_content.h,
// quad/dds/safe_type.h): bad numbers and quaternion norms per message type, and a payload
// that the generated type support cannot decode.
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "QuadPubSubTypes.h"
#include "quad/dds/safe_type.h"
#include "quad/dds/sample_content.h"

namespace quad::dds {
namespace {

quad_msgs::Measurement measurement() {
  quad_msgs::Measurement m;
  m.p_W({1.0, 2.0, 3.0});
  m.q_WB({0.8924, 0.0, 0.2588, 0.3696});  // norm 1 to 1e-4
  return m;
}

TEST(SampleContent, ANumberIsBadWhenNotFiniteOrBeyondAMillion) {
  EXPECT_TRUE(content_of(measurement()).finite);
  quad_msgs::Measurement m = measurement();
  m.w_B()[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(content_of(m).finite);
  m = measurement();
  m.v_W()[0] = std::numeric_limits<double>::infinity();  // the velocity sensor's too
  EXPECT_FALSE(content_of(m).finite);
  m = measurement();
  m.header().t(-std::numeric_limits<double>::infinity());
  EXPECT_FALSE(content_of(m).finite);
  m = measurement();
  m.p_W()[0] = 1e6;  // kMaxMagnitude itself is allowed
  EXPECT_TRUE(content_of(m).finite);
  m.p_W()[0] = -1.0000001e6;
  EXPECT_FALSE(content_of(m).finite);
  quad_msgs::Actuator a;
  a.theta_hat()[1] = 1e300;  // finite, but it would overflow the plant's integration
  EXPECT_FALSE(content_of(a).finite);
  quad_msgs::Estimate e;
  e.p_tilde_W()[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(content_of(e).finite);
}

TEST(SampleContent, QuaternionNormsOfMeasurementTruthAndSetpoint) {
  const SampleContent c = content_of(measurement());
  EXPECT_TRUE(c.has_quaternion);
  EXPECT_NEAR(c.quaternion_norm, 1.0, 1e-4);
  quad_msgs::AttitudeSetpoint sp;
  sp.q_d({0.0, 0.0, 3.0, 4.0});  // norm 5
  EXPECT_DOUBLE_EQ(content_of(sp).quaternion_norm, 5.0);
  quad_msgs::Truth t;
  EXPECT_TRUE(content_of(t).has_quaternion);  // all zeros: norm 0, which the guard refuses
  EXPECT_DOUBLE_EQ(content_of(t).quaternion_norm, 0.0);
  EXPECT_FALSE(content_of(quad_msgs::Estimate{}).has_quaternion);
  EXPECT_FALSE(content_of(quad_msgs::Actuator{}).has_quaternion);
}

TEST(SafeType, APayloadWithAnUnknownEncapsulationIsRefusedNotThrown) {
  quad_msgs::MeasurementPubSubType generated;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      generated.getSerializedSizeProvider(nullptr)());
  quad_msgs::Measurement m = measurement();
  ASSERT_TRUE(generated.serialize(&m, &payload));
  payload.data[1] = 0x7f;  // encapsulation id 0x007f: no such CDR kind
  quad_msgs::Measurement back;
  EXPECT_THROW(generated.deserialize(&payload, &back), eprosima::fastcdr::exception::Exception);
  SafeType<quad_msgs::MeasurementPubSubType> safe;
  EXPECT_FALSE(safe.deserialize(&payload, &back));
  payload.data[1] = 0x01;  // CDR little-endian again: decodes
  EXPECT_TRUE(safe.deserialize(&payload, &back));
  EXPECT_EQ(back, m);
}

}  // namespace
}  // namespace quad::dds
