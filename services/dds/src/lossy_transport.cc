#include "quad/dds/lossy_transport.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/TransportReceiverInterface.h>

namespace quad::dds {

LossyUdpDescriptor::LossyUdpDescriptor(double loss_probability, std::uint64_t s)
    : frtps::ChainingTransportDescriptor(std::make_shared<frtps::UDPv4TransportDescriptor>()),
      loss(loss_probability),
      seed(s) {}

frtps::TransportInterface* LossyUdpDescriptor::create_transport() const {
  return new LossyUdpTransport(*this);
}

LossyUdpTransport::LossyUdpTransport(const LossyUdpDescriptor& d)
    : frtps::ChainingTransport(d), descriptor_(d), rng_(d.seed) {}

bool LossyUdpTransport::send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
                             const eprosima::fastrtps::rtps::octet* send_buffer,
                             uint32_t send_buffer_size,
                             eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
                             eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
                             const std::chrono::steady_clock::time_point& timeout) {
  return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                   destination_locators_end, timeout);
}

void LossyUdpTransport::receive(frtps::TransportReceiverInterface* next_receiver,
                                const eprosima::fastrtps::rtps::octet* receive_buffer,
                                uint32_t receive_buffer_size,
                                const eprosima::fastrtps::rtps::Locator_t& local_locator,
                                const eprosima::fastrtps::rtps::Locator_t& remote_locator) {
  ++*descriptor_.received;
  bool drop;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    drop = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < descriptor_.loss;
  }
  if (drop) {
    ++*descriptor_.dropped;
    return;
  }
  next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
}

}  // namespace quad::dds
