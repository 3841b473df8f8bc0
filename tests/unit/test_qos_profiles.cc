// The QoS file (deploy/qos/quad_qos.xml) as Fast DDS reads it: the participant's lease is
// infinite (so Fast DDS 2.9's lease timer, whose race with a leaving participant asserts, never
// runs: the file's comment).
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace fdds = eprosima::fastdds::dds;

class QosProfiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(
                  QUAD_SOURCE_DIR "/deploy/qos/quad_qos.xml"),
              0);
  }
};

TEST_F(QosProfiles, TheParticipantLeaseIsInfinite) {
  fdds::DomainParticipantQos qos;
  ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                "quad_participant", qos),
            0);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.leaseDuration,
            eprosima::fastrtps::c_TimeInfinite);
}
