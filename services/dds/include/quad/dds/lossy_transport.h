// Transport-level loss (issue "faults", item 2): a Fast DDS ChainingTransport around UDPv4
// that drops each received datagram with probability `loss` (data, heartbeats, acknacks and
// discovery alike), seeded. A process that uses it has UDP only (no shared memory), so every
// sample crosses it; RELIABLE traffic is then repaired by retransmission, which is what the
// test shows: a lock-step run with 20 % of datagrams dropped gives the fault-free numbers.
// (Delaying datagrams is not done here: a receive callback cannot be deferred safely past
// its channel's lifetime. Latency is injected per topic at the readers: fault_gate.h.)
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

namespace quad::dds {

namespace frtps = eprosima::fastdds::rtps;

struct LossyUdpDescriptor : public frtps::ChainingTransportDescriptor {
  LossyUdpDescriptor(double loss_probability, std::uint64_t seed);
  frtps::TransportInterface* create_transport() const override;
  double loss;
  std::uint64_t seed;
  // Datagrams dropped by every transport made from this descriptor.
  std::shared_ptr<std::atomic<long>> dropped = std::make_shared<std::atomic<long>>(0);
  std::shared_ptr<std::atomic<long>> received = std::make_shared<std::atomic<long>>(0);
};

class LossyUdpTransport : public frtps::ChainingTransport {
 public:
  explicit LossyUdpTransport(const LossyUdpDescriptor& d);
  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }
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
  LossyUdpDescriptor descriptor_;
  std::mutex mutex_;
  std::mt19937_64 rng_;
};

}  // namespace quad::dds
