// UDP for what shared memory does not reach (quad/dds/shm_first_udp.h): the chained UDPv4
// transport's locator selection leaves out a topic's endpoint that has a shared-memory locator,
// and keeps the others (UDP only, builtin); against Fast DDS's own UDPv4 transport, which
// selects the UDP locator of every entry (the duplicate sends).
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <fastdds/rtps/common/LocatorSelector.hpp>
#include <memory>

#include "quad/dds/shm_first_udp.h"

namespace {

namespace rtps = eprosima::fastrtps::rtps;

rtps::Locator_t udp_locator(std::uint32_t port) {
  rtps::Locator_t l;
  rtps::IPLocator::createLocator(LOCATOR_KIND_UDPv4, "127.0.0.1", port, l);
  return l;
}

rtps::Locator_t shm_locator(std::uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_SHM;
  l.port = port;
  return l;
}

// A remote endpoint: prefix `n`, entity `entity`, its unicast locators.
struct Remote {
  rtps::LocatorSelectorEntry entry{4, 4};
  Remote(std::uint8_t n, const rtps::EntityId_t& entity, bool shm) {
    entry.remote_guid.guidPrefix.value[0] = n;
    entry.remote_guid.entityId = entity;
    if (shm) entry.unicast.push_back(shm_locator(7411u + n));
    entry.unicast.push_back(udp_locator(7413u + n));
  }
  // Whether the selection sends to this entry's UDP locator.
  bool udp_selected() const {
    for (std::size_t i : entry.state.unicast)
      if (entry.unicast[i].kind == LOCATOR_KIND_UDPv4) return true;
    return false;
  }
};

struct Selection {
  Remote shm_reader{1, rtps::EntityId_t(0x00000107u), true};   // a topic's reader, this host
  Remote udp_reader{2, rtps::EntityId_t(0x00000207u), false};  // one on UDP only
  Remote discovery{3, rtps::c_EntityId_SEDPPubReader, true};   // builtin, this host
  rtps::LocatorSelector selector{eprosima::fastrtps::ResourceLimitedContainerConfig(8, 8)};
  explicit Selection(const eprosima::fastdds::rtps::TransportInterface& t) {
    for (Remote* r : {&shm_reader, &udp_reader, &discovery}) selector.add_entry(&r->entry);
    selector.reset(true);
    selector.selection_start();
    t.select_locators(selector);
  }
};

}  // namespace

TEST(ShmFirstUdp, FastDdsOwnUdpSelectsEveryEntryEvenThoseSharedMemoryReaches) {
  const std::unique_ptr<eprosima::fastdds::rtps::TransportInterface> udp(
      eprosima::fastdds::rtps::UDPv4TransportDescriptor().create_transport());
  const Selection s(*udp);
  EXPECT_TRUE(s.shm_reader.udp_selected());  // the copy the reader's UDP thread drops
  EXPECT_TRUE(s.udp_reader.udp_selected());
  EXPECT_TRUE(s.discovery.udp_selected());
}

TEST(ShmFirstUdp, ATopicsEndpointThatSharedMemoryReachesGetsNoUdp) {
  const std::unique_ptr<eprosima::fastdds::rtps::TransportInterface> udp(
      quad::dds::ShmFirstUdpDescriptor(
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>())
          .create_transport());
  const Selection s(*udp);
  EXPECT_FALSE(s.shm_reader.udp_selected());
  EXPECT_TRUE(s.shm_reader.entry.enabled);   // left as it was, for the other transports
  EXPECT_TRUE(s.udp_reader.udp_selected());  // UDP is its only way
  EXPECT_TRUE(s.discovery.udp_selected());   // builtin endpoints keep both
  EXPECT_TRUE(s.selector.is_selected(udp_locator(7415)));
  EXPECT_FALSE(s.selector.is_selected(udp_locator(7414)));
}
