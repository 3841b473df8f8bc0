#include "quad/roles/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace quad::roles {

void LatencyHistogram::add(double us) {
  if (!std::isfinite(us)) return;
  const double clamped = std::clamp(us, 0.0, static_cast<double>(kBins - 1));
  ++bins_[static_cast<std::size_t>(clamped)];
  if (count_ == 0 || us > max_) max_ = us;
  ++count_;
}

double LatencyHistogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  const long rank = static_cast<long>(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1));
  long seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen > rank) return b == kBins - 1 ? max_ : std::min(b + 0.5, max_);
  }
  return max_;
}

}  // namespace quad::roles
