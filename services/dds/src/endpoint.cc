#include "quad/dds/endpoint.h"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace quad::dds {

void Wakeup::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = true;
  }
  cv_.notify_one();
}

bool Wakeup::wait_for(std::chrono::microseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool woke = cv_.wait_for(lock, timeout, [this] { return pending_; });
  pending_ = false;
  return woke;
}

void Dispatcher::set(std::function<bool()> handler) {
  std::lock_guard<std::mutex> lock(mutex_);
  handler_ = std::move(handler);
  has_handler_ = static_cast<bool>(handler_);
}

bool Dispatcher::run(bool wait) {
  pending_ = true;
  while (pending_ && !done_) {
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (wait) {
      lock.lock();
    } else if (!lock.try_lock()) {
      return done_;  // the thread inside sees pending_ once it leaves
    }
    pending_ = false;
    try {
      if (handler_ && handler_()) done_ = true;
    } catch (...) {
      error_ = std::current_exception();
      done_ = true;
    }
  }
  return done_;
}

std::exception_ptr Dispatcher::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void log_refusal(const std::string& topic, unsigned vehicle, unsigned long long step,
                 Rejection why) {
  spdlog::warn(
      "{}: vehicle {}: refused a sample of step {}: {} (the last good value is kept; "
      "further refusals of this kind are counted in the link reports)",
      topic, vehicle, step, to_string(why));
}

void EndpointListener::poke() {
  if (wakeup_) wakeup_->notify();
}

void EndpointListener::on_data_available(fdds::DataReader*) {
  // With a handler the data is dealt with here; the main loop only needs to hear of the end.
  // Without one, or with one kept to the main thread, the main loop takes it.
  if (!dispatcher_ || !dispatcher_->has_handler() || dispatcher_->main_only() || dispatcher_->run())
    poke();
}

void EndpointListener::on_subscription_matched(fdds::DataReader*,
                                               const fdds::SubscriptionMatchedStatus& s) {
  status.matched = s.current_count;
  if (s.current_count_change < 0 && owners) owners->forget(s.last_publication_handle);
  spdlog::debug("{}: reader matched {} writer(s)", topic_, s.current_count);
  event("reader matched " + std::to_string(s.current_count) + " writer(s) (" +
        (s.current_count_change >= 0 ? "+" : "") + std::to_string(s.current_count_change) + ")");
  poke();
}

void EndpointListener::on_requested_deadline_missed(fdds::DataReader*,
                                                    const fdds::RequestedDeadlineMissedStatus& s) {
  const bool in_run = running_->load();
  ++(in_run ? status.deadline_missed : status.deadline_missed_outside);
  if (in_run) {
    meter.on_deadline_missed(s.last_instance_handle, s.total_count_change);
    if (clock_) status.deadline_missed_at.note(clock_->now_ns());
  }
  spdlog::debug("{}: deadline missed (total {})", topic_, s.total_count);
  event("requested deadline missed (total " + std::to_string(s.total_count) + ")");
  poke();
}

void EndpointListener::on_liveliness_changed(fdds::DataReader*,
                                             const fdds::LivelinessChangedStatus& s) {
  status.alive_writers = s.alive_count;
  event("liveliness changed: " + std::to_string(s.alive_count) + " writer(s) alive, " +
        std::to_string(s.not_alive_count) + " not alive");
  if (s.not_alive_count_change > 0 && running_->load()) {
    status.liveliness_lost += s.not_alive_count_change;
    long long never = 0;
    if (clock_) {
      const long long now = clock_->now_ns();
      status.first_liveliness_lost_ns.compare_exchange_strong(never, now);
      status.liveliness_lost_at.note(now);
    }
    meter.on_liveliness_lost(s.last_publication_handle, s.not_alive_count_change);
    spdlog::warn("{}: {} writer(s) lost liveliness ({} alive)", topic_, s.not_alive_count_change,
                 s.alive_count);
  }
  poke();
}

void EndpointListener::on_requested_incompatible_qos(
    fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) {
  ++status.incompatible_qos;
  spdlog::error("{}: a writer offers incompatible QoS (policy id {})", topic_, s.last_policy_id);
  event("incompatible QoS offered (policy id " + std::to_string(s.last_policy_id) + ")");
}

void EndpointListener::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  status.samples_lost = s.total_count;
  spdlog::warn("{}: {} sample(s) lost so far", topic_, s.total_count);
  event("samples lost (total " + std::to_string(s.total_count) + ")");
  poke();
}

void EndpointListener::on_publication_matched(fdds::DataWriter*,
                                              const fdds::PublicationMatchedStatus& s) {
  status.matched = s.current_count;
  spdlog::debug("{}: writer matched {} reader(s)", topic_, s.current_count);
  event("writer matched " + std::to_string(s.current_count) + " reader(s) (" +
        (s.current_count_change >= 0 ? "+" : "") + std::to_string(s.current_count_change) + ")");
  poke();
}

void EndpointListener::on_offered_deadline_missed(fdds::DataWriter*,
                                                  const fdds::OfferedDeadlineMissedStatus& s) {
  ++(running_->load() ? status.deadline_missed : status.deadline_missed_outside);
  spdlog::debug("{}: offered deadline missed (total {})", topic_, s.total_count);
}

void EndpointListener::on_offered_incompatible_qos(fdds::DataWriter*,
                                                   const fdds::OfferedIncompatibleQosStatus& s) {
  ++status.incompatible_qos;
  spdlog::error("{}: a reader requests incompatible QoS (policy id {})", topic_, s.last_policy_id);
}

}  // namespace quad::dds
