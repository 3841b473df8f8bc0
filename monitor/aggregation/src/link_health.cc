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
  arrivals_ns_.push_back(recv_ns);
  const long long window_ns = static_cast<long long>(cfg_.rate_window_s * 1e9);
  while (!arrivals_ns_.empty() && arrivals_ns_.front() <= recv_ns - window_ns)
    arrivals_ns_.pop_front();
  latencies_us_.push_back(1e-3 * static_cast<double>(recv_ns - send_ns));
  while (latencies_us_.size() > cfg_.latency_window) latencies_us_.pop_front();
}

LinkStats LinkHealth::stats(long long now_ns) const {
  LinkStats s;
  s.samples = samples_;
  s.lost = lost_;
  s.out_of_order = out_of_order_;
  s.deadline_missed = deadline_missed_;
  s.liveliness_lost = liveliness_lost_;
  s.writer_changes = writer_changes_;
  s.gap_max_s = 1e-9 * static_cast<double>(gap_max_ns_);
  const long long window_ns = static_cast<long long>(cfg_.rate_window_s * 1e9);
  const auto recent = std::count_if(arrivals_ns_.begin(), arrivals_ns_.end(),
                                    [&](long long t) { return t > now_ns - window_ns; });
  s.rate_hz = static_cast<double>(recent) / cfg_.rate_window_s;
  if (samples_ > 0) {
    s.age_s = 1e-9 * static_cast<double>(now_ns - last_recv_ns_);
    s.stale = s.age_s > cfg_.stale_after_s;
    // Two selections, not a sort: the reports run on the loop's thread, and at 96 vehicles
    // sorting every link's 512 latencies five times a second delayed whole steps.
    std::vector<double> v(latencies_us_.begin(), latencies_us_.end());
    const auto q = [&](double f) {
      const auto k = static_cast<std::ptrdiff_t>(f * static_cast<double>(v.size() - 1));
      std::nth_element(v.begin(), v.begin() + k, v.end());
      return v[static_cast<std::size_t>(k)];
    };
    s.latency_p99_us = q(0.99);
    s.latency_p50_us = q(0.5);
  }
  return s;
}

}  // namespace quad
