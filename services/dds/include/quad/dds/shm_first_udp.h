// UDP for what shared memory does not reach: a Fast DDS ChainingTransport around UDPv4 that
// selects no UDP locator for a remote user endpoint (a reader or writer of a topic) that also
// has a shared-memory locator, so a sample to a process on this host goes once, not twice.
//
// Why: Fast DDS 2.9 hands every transport the whole selection (NetworkFactory::select_locators)
// and each picks the remote locators of its kind, so a reader that announces both its
// shared-memory port and 127.0.0.1 gets every sample of a BEST_EFFORT writer by both (strace
// of a 256-vehicle real-time run: each loop sample set also sent with sendto to its readers'
// UDP ports; the reliable record feeds went by shared memory only), and the reader's UDP
// thread receives and drops the copy: a sendto and a receive per sample and reader for
// nothing, on the loop's path (what it cost: docs/performance.md, "A sample sent twice").
//
// What keeps UDP: an endpoint with no shared-memory locator (a process on another host, or
// one on UDP only: quadctl, a standby attitude controller, a respawned process, Fast DDS drops
// a remote shared-memory locator of another host on discovery), and the builtin endpoints
// (discovery, liveliness), which stay on both, as the project's localhost discovery needs
// (participant.cc).
#pragma once

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <memory>

namespace quad::dds {

namespace frtps = eprosima::fastdds::rtps;

struct ShmFirstUdpDescriptor : public frtps::ChainingTransportDescriptor {
  // `udp`: the UDPv4 transport as configured (interfaces, buffers, ports), chained as it is.
  explicit ShmFirstUdpDescriptor(std::shared_ptr<frtps::UDPv4TransportDescriptor> udp)
      : frtps::ChainingTransportDescriptor(std::move(udp)) {}
  frtps::TransportInterface* create_transport() const override;
};

class ShmFirstUdpTransport : public frtps::ChainingTransport {
 public:
  explicit ShmFirstUdpTransport(const ShmFirstUdpDescriptor& d)
      : frtps::ChainingTransport(d), descriptor_(d) {}
  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }
  // UDPv4's selection, without the user endpoints that have a shared-memory locator.
  void select_locators(eprosima::fastrtps::rtps::LocatorSelector& selector) const override;
  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
            const eprosima::fastrtps::rtps::octet* send_buffer, uint32_t send_buffer_size,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override;
  void receive(frtps::TransportReceiverInterface* next_receiver,
               const eprosima::fastrtps::rtps::octet* receive_buffer, uint32_t receive_buffer_size,
               const eprosima::fastrtps::rtps::Locator_t& local_locator,
               const eprosima::fastrtps::rtps::Locator_t& remote_locator) override;

 private:
  ShmFirstUdpDescriptor descriptor_;
};

}  // namespace quad::dds
