#include "quad/dds/lossy_transport.h"

#include <fastdds/rtps/transport/TransportReceiverInterface.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <chrono>

namespace quad::dds {
namespace {
long long steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

DatagramDelay::DatagramDelay(double delay_s)
    : delay_ns_(static_cast<long long>(delay_s * 1e9)), thread_([this] { run(); }) {}

DatagramDelay::~DatagramDelay() { stop(); }

void DatagramDelay::hold(frtps::TransportReceiverInterface* receiver,
                         const eprosima::fastrtps::rtps::octet* data, uint32_t size,
                         const eprosima::fastrtps::rtps::Locator_t& local,
                         const eprosima::fastrtps::rtps::Locator_t& remote) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    queue_.push_back(
        Datagram{steady_ns() + delay_ns_, receiver, {data, data + size}, local, remote});
  }
  cv_.notify_one();
}

void DatagramDelay::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void DatagramDelay::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (queue_.empty()) {
      cv_.wait(lock);
      continue;
    }
    const auto due =
        std::chrono::steady_clock::time_point(std::chrono::nanoseconds(queue_.front().due_ns));
    if (std::chrono::steady_clock::now() < due) {
      cv_.wait_until(lock, due);
      continue;
    }
    Datagram d = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();  // stop() waits for this hand-over (join), never for the lock
    d.receiver->OnDataReceived(d.bytes.data(), static_cast<uint32_t>(d.bytes.size()), d.local,
                               d.remote);
    ++delivered_;
    lock.lock();
  }
}

LossyUdpDescriptor::LossyUdpDescriptor(double loss_probability, double delay_seconds,
                                       std::uint64_t s)
    : frtps::ChainingTransportDescriptor(std::make_shared<frtps::UDPv4TransportDescriptor>()),
      loss(loss_probability),
      delay_s(delay_seconds),
      seed(s) {
  if (delay_s > 0.0) this->delay = std::make_shared<DatagramDelay>(delay_s);
}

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
  bool drop = false;
  if (descriptor_.loss > 0.0) {
    std::lock_guard<std::mutex> lock(mutex_);
    drop = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < descriptor_.loss;
  }
  if (drop) {
    ++*descriptor_.dropped;
    return;
  }
  if (descriptor_.delay) {
    descriptor_.delay->hold(next_receiver, receive_buffer, receive_buffer_size, local_locator,
                            remote_locator);
    return;
  }
  next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
}

}  // namespace quad::dds
