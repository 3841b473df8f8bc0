#include "quad/dds/shm_first_udp.h"

#include <fastdds/rtps/transport/TransportReceiverInterface.h>

#include <algorithm>
#include <fastdds/rtps/common/LocatorSelector.hpp>
#include <vector>

namespace quad::dds {

namespace rtps = eprosima::fastrtps::rtps;

namespace {
// A topic's reader or writer: entity kinds 0x00-0x3F are user-defined, 0xC0-0xFF builtin.
bool user_endpoint(const rtps::GUID_t& g) { return (g.entityId.value[3] & 0xC0) == 0; }

bool has_shm(const rtps::LocatorSelectorEntry& e) {
  return std::any_of(e.unicast.begin(), e.unicast.end(),
                     [](const rtps::Locator_t& l) { return l.kind == LOCATOR_KIND_SHM; });
}
}  // namespace

frtps::TransportInterface* ShmFirstUdpDescriptor::create_transport() const {
  return new ShmFirstUdpTransport(*this);
}

void ShmFirstUdpTransport::select_locators(rtps::LocatorSelector& selector) const {
  // The low-level transport starts from each entry's `enabled` (transport_starts()): the
  // entries shared memory reaches are switched off for it, and back on after.
  thread_local std::vector<rtps::LocatorSelectorEntry*> held;
  held.clear();
  for (rtps::LocatorSelectorEntry* e : selector.transport_starts())
    if (e->enabled && user_endpoint(e->remote_guid) && has_shm(*e)) {
      e->enabled = false;
      held.push_back(e);
    }
  low_level_transport_->select_locators(selector);
  for (rtps::LocatorSelectorEntry* e : held) e->enabled = true;
}

bool ShmFirstUdpTransport::send(rtps::SenderResource* low_sender_resource,
                                const rtps::octet* send_buffer, uint32_t send_buffer_size,
                                rtps::LocatorsIterator* destination_locators_begin,
                                rtps::LocatorsIterator* destination_locators_end,
                                const std::chrono::steady_clock::time_point& timeout) {
  return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                   destination_locators_end, timeout);
}

void ShmFirstUdpTransport::receive(frtps::TransportReceiverInterface* next_receiver,
                                   const rtps::octet* receive_buffer, uint32_t receive_buffer_size,
                                   const rtps::Locator_t& local_locator,
                                   const rtps::Locator_t& remote_locator) {
  next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
}

}  // namespace quad::dds
