#include "quad/monitor/signal_window.h"

#include <algorithm>
#include <cmath>

namespace quad {

void SignalWindow::add(double t, double value) {
  if (!std::isfinite(value)) {
    ++non_finite_;
    return;
  }
  samples_.emplace_back(t, value);
  max_ = std::max(max_, std::abs(value));
  while (samples_.front().first <= t - window_) samples_.pop_front();
}

// Summed afresh on each call (views ask a few times a second): a running sum that subtracts
// what leaves the window keeps ~1e-15 of a metre-sized transient, next to the 1e-10 signals
// of a settled loop.
double SignalWindow::rms() const {
  if (samples_.empty()) return 0.0;
  double sum_sq = 0.0;
  for (const auto& s : samples_) sum_sq += s.second * s.second;
  return std::sqrt(sum_sq / static_cast<double>(samples_.size()));
}

double SignalWindow::window_max() const {
  double m = 0.0;
  for (const auto& s : samples_) m = std::max(m, std::abs(s.second));
  return m;
}

}  // namespace quad
