#include "quad/monitor/link_health.h"

#include <algorithm>

namespace quad {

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
  // The arrivals' ring has a power-of-two size: an index is masked, not divided.
  const long long window_ns = static_cast<long long>(cfg_.rate_window_s * 1e9);
  std::size_t mask = arrivals_ns_.size() - 1;
  while (arrivals_n_ > 0 && arrivals_ns_[arrivals_head_] <= recv_ns - window_ns) {
    arrivals_head_ = (arrivals_head_ + 1) & mask;
    --arrivals_n_;
  }
  if (arrivals_n_ == arrivals_ns_.size()) {  // full: unroll into one twice the size
    std::vector<long long> grown(arrivals_ns_.empty() ? 64 : 2 * arrivals_ns_.size());
    for (std::size_t i = 0; i < arrivals_n_; ++i)
      grown[i] = arrivals_ns_[(arrivals_head_ + i) & mask];
    arrivals_ns_.swap(grown);
    arrivals_head_ = 0;
    mask = arrivals_ns_.size() - 1;
  }
  arrivals_ns_[(arrivals_head_ + arrivals_n_) & mask] = recv_ns;
  ++arrivals_n_;
  const double latency_us = 1e-3 * static_cast<double>(recv_ns - send_ns);
  if (latencies_us_.size() < cfg_.latency_window) {
    latencies_us_.push_back(latency_us);
  } else if (cfg_.latency_window > 0) {
    latencies_us_[latencies_next_] = latency_us;
    if (++latencies_next_ == cfg_.latency_window) latencies_next_ = 0;
  }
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
  const long long window_ns = static_cast<long long>(cfg_.rate_window_s * 1e9);
  long recent = 0;  // the ring is in time order: count back from the newest
  for (std::size_t i = arrivals_n_; i-- > 0;) {
    if (arrivals_ns_[(arrivals_head_ + i) & (arrivals_ns_.size() - 1)] <= now_ns - window_ns) break;
    ++recent;
  }
  s.rate_hz = static_cast<double>(recent) / cfg_.rate_window_s;
  if (samples_ > 0) {
    s.age_s = 1e-9 * static_cast<double>(now_ns - last_recv_ns_);
    s.stale = s.age_s > cfg_.stale_after_s;
  }
  return s;
}

LinkStats LinkHealth::stats(long long now_ns) const {
  LinkStats s = counts(now_ns);
  std::vector<double> v(latencies_us_);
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
