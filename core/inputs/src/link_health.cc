#include "quad/inputs/link_health.h"

#include <algorithm>

namespace quad {

LinkHealth::LinkHealth(const Config& c)
    : cfg_(c),
      slot_ns_(std::max(1LL, static_cast<long long>(c.rate_window_s * 1e9) / kRateSlots)) {}

void LinkHealth::on_sample(long step, long long send_ns, long long recv_ns) {
  ++samples_;
  if (last_step_ >= 0 && step <= last_step_) {
    ++out_of_order_;
    // A step of an earlier gap, arriving late (reordered): not lost after all.
    auto it = std::find(missing_.begin(), missing_.end(), step);
    if (it != missing_.end()) {
      missing_.erase(it);
      --lost_;
    }
  } else {
    if (last_step_ >= 0) {
      lost_ += step - last_step_ - 1;
      for (long k = std::max(last_step_ + 1, step - static_cast<long>(kMissingKept)); k < step; ++k)
        missing_.push_back(k);
      while (missing_.size() > kMissingKept) missing_.pop_front();
    }
    last_step_ = step;
  }
  if (samples_ > 1) gap_max_ns_ = std::max(gap_max_ns_, recv_ns - last_recv_ns_);
  last_recv_ns_ = std::max(last_recv_ns_, recv_ns);
  if (samples_ == 1) first_recv_ns_ = recv_ns;
  const long long slot = recv_ns / slot_ns_;
  if (slot > newest_slot_) {  // the slots between the last arrival's and this one are empty
    for (long long k = std::max(newest_slot_ + 1, slot - kRateSlots + 1); k <= slot; ++k)
      arrivals_[ring(k)] = 0;
    newest_slot_ = slot;
  }
  if (slot > newest_slot_ - kRateSlots) ++arrivals_[ring(slot)];
  const auto latency_us = static_cast<float>(1e-3 * static_cast<double>(recv_ns - send_ns));
  if (latencies_us_.size() < cfg_.latency_window) {
    latencies_us_.push_back(latency_us);
  } else if (cfg_.latency_window > 0) {
    latencies_us_[latencies_next_] = latency_us;
    if (++latencies_next_ == cfg_.latency_window) latencies_next_ = 0;
  }
}

std::size_t LinkHealth::ring(long long slot) {
  return static_cast<std::size_t>(((slot % kRateSlots) + kRateSlots) % kRateSlots);
}

LinkStats LinkHealth::counts(long long now_ns) const {
  LinkStats s;
  s.samples = samples_;
  s.lost = lost_;
  s.out_of_order = out_of_order_;
  s.deadline_missed = deadline_missed_;
  s.liveliness_lost = liveliness_lost_;
  s.writer_changes = writer_changes_;
  s.gap_max_s = 1e-9 * static_cast<double>(gap_max_ns_);
  const long long width = slot_ns_;
  const long long now_slot = now_ns / width;
  long recent = 0;  // arrivals in the slots now_slot - kRateSlots + 1 .. now_slot
  for (long long k = std::max(now_slot - kRateSlots + 1, newest_slot_ - kRateSlots + 1);
       k <= std::min(now_slot, newest_slot_); ++k)
    recent += arrivals_[ring(k)];
  const long long from = std::max((now_slot - kRateSlots + 1) * width, first_recv_ns_);
  // A span that opens at the first arrival holds one interval fewer than arrivals.
  const long intervals = from == first_recv_ns_ ? recent - 1 : recent;
  if (intervals > 0 && now_ns > from)
    s.rate_hz = 1e9 * static_cast<double>(intervals) / static_cast<double>(now_ns - from);
  if (samples_ > 0) {
    s.age_s = 1e-9 * static_cast<double>(now_ns - last_recv_ns_);
    s.stale = s.age_s > cfg_.stale_after_s;
  }
  return s;
}

LinkStats LinkHealth::stats(long long now_ns) const {
  LinkStats s = counts(now_ns);
  std::vector<double> v(latencies_us_.begin(), latencies_us_.end());
  set_latency_percentiles(s, v);
  return s;
}

void set_latency_percentiles(LinkStats& s, std::vector<double>& latencies) {
  if (latencies.empty()) return;
  // Two selections, not a sort (the reports come five times a second, for every link).
  const auto q = [&](double f) {
    const auto k = static_cast<std::ptrdiff_t>(f * static_cast<double>(latencies.size() - 1));
    std::nth_element(latencies.begin(), latencies.begin() + k, latencies.end());
    return latencies[static_cast<std::size_t>(k)];
  };
  s.latency_p99_us = q(0.99);
  s.latency_p50_us = q(0.5);
}

}  // namespace quad
