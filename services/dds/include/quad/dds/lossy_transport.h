// Transport-level faults (docs/operations.md, "Loss and delay in the transport"): a Fast DDS
// ChainingTransport around UDPv4 that drops each received datagram with probability `loss` and
// delays the rest by a fixed `delay_s` (data, heartbeats, acknacks and discovery alike), seeded. A
// process that uses it has UDP only (no shared memory), so every sample crosses it; RELIABLE
// traffic is then repaired by retransmission, which is what the test shows: a lock-step run with 20
// % of datagrams dropped, or delayed, gives the fault-free numbers, only slower. Delayed datagrams
// are copied and handed on in arrival order by one thread per process (DatagramDelay); Node stops
// it before it deletes the participant, so nothing is handed to a receiver that is gone. Per-topic
// latency with jitter is injected at the readers instead (fault_gate.h).
#pragma once

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

namespace quad::dds {

namespace frtps = eprosima::fastdds::rtps;

// Holds received datagrams for a fixed time, then hands them on, in arrival order.
class DatagramDelay {
 public:
  explicit DatagramDelay(double delay_s);
  ~DatagramDelay();
  DatagramDelay(const DatagramDelay&) = delete;
  DatagramDelay& operator=(const DatagramDelay&) = delete;
  void hold(frtps::TransportReceiverInterface* receiver,
            const eprosima::fastrtps::rtps::octet* data, uint32_t size,
            const eprosima::fastrtps::rtps::Locator_t& local,
            const eprosima::fastrtps::rtps::Locator_t& remote);
  // Hands on nothing more (what is held is dropped) and returns once no hand-over runs.
  void stop();
  long delivered() const { return delivered_; }

 private:
  struct Datagram {
    long long due_ns;
    frtps::TransportReceiverInterface* receiver;
    std::vector<eprosima::fastrtps::rtps::octet> bytes;
    eprosima::fastrtps::rtps::Locator_t local, remote;
  };
  void run();
  const long long delay_ns_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Datagram> queue_;
  bool stop_ = false;
  std::atomic<long> delivered_{0};
  std::thread thread_;
};

struct LossyUdpDescriptor : public frtps::ChainingTransportDescriptor {
  LossyUdpDescriptor(double loss_probability, double delay_s, std::uint64_t seed);
  frtps::TransportInterface* create_transport() const override;
  double loss;
  double delay_s;
  std::uint64_t seed;
  // Datagrams dropped by every transport made from this descriptor.
  std::shared_ptr<std::atomic<long>> dropped = std::make_shared<std::atomic<long>>(0);
  std::shared_ptr<std::atomic<long>> received = std::make_shared<std::atomic<long>>(0);
  std::shared_ptr<DatagramDelay> delay;  // null without a delay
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
