#include "quad/monitor/series_buffer.h"

#include <algorithm>

namespace quad {

void SeriesBuffer::add(const SeriesPoint& p) {
  if (!points_.empty() && p.t < points_.back().t + dt_ - 1e-12) return;
  points_.push_back(p);
  if (points_.size() <= cap_) return;
  std::vector<SeriesPoint> kept;
  kept.reserve(cap_ / 2 + 1);
  for (std::size_t i = 0; i < points_.size(); i += 2) kept.push_back(points_[i]);
  points_ = std::move(kept);
  dt_ *= 2.0;
}

std::vector<SeriesPoint> SeriesBuffer::since(double t) const {
  const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                   [](double v, const SeriesPoint& p) { return v < p.t; });
  return {it, points_.end()};
}

}  // namespace quad
