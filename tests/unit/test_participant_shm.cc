// A participant's shared-memory segment (quad/dds/participant.h, shm_segment_min): the profile's
// 2 MiB unless a process asks for more, never less; through a real Fast DDS participant.
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "quad/dds/participant.h"

namespace {

using namespace quad::dds;

// The segment size of the participant's shared-memory transport (0: it has none).
std::uint32_t segment_of(std::uint32_t wanted) {
  ParticipantOptions o;
  o.domain = 124;
  o.qos_file = std::string(QUAD_BINARY_DIR) + "/bin/quad_qos.xml";
  o.name = "test_participant_shm";
  o.shm_segment_min = wanted;
  Participant p(o);
  fdds::DomainParticipantQos qos;
  p.raw()->get_qos(qos);
  for (const auto& t : qos.transport().user_transports)
    if (const auto* shm =
            dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(t.get()))
      return shm->segment_size();
  return 0;
}

}  // namespace

TEST(ParticipantShm, TheProfilesSegmentUnlessMoreIsAskedFor) {
  EXPECT_EQ(segment_of(0), 2u * 1024 * 1024);      // quad_qos.xml's
  EXPECT_EQ(segment_of(65536), 2u * 1024 * 1024);  // one vehicle's 64 KiB: less, so the profile's
  EXPECT_EQ(segment_of(256 * 65536), 16u * 1024 * 1024);  // 256 vehicles
}
