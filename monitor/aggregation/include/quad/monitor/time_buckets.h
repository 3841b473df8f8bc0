// Equal time buckets over a span, for cutting a chart's series to its width in pixels
// (series_buffer.h, timeline.h). Pure: std only.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace quad {

// `buckets` equal buckets over [t0, t1]; t1 falls in the last. A span of 0: one bucket.
class TimeBuckets {
 public:
  TimeBuckets(double t0, double t1, std::size_t buckets) : t0_(t0), span_(t1 - t0), n_(buckets) {}
  std::size_t of(double t) const {
    if (!(span_ > 0.0)) return 0;
    const double k = (t - t0_) / span_ * static_cast<double>(n_);
    return k <= 0.0 ? 0 : std::min(n_ - 1, static_cast<std::size_t>(k));
  }

 private:
  double t0_, span_;
  std::size_t n_;
};

// `points` (by time, each with a member t) cut to at most `buckets`: the points of a bucket
// folded into its first by merge(kept, next). Fewer points than buckets, or buckets 0, come back
// as they are.
template <typename Point, typename Merge>
std::vector<Point> reduce_to_buckets(const std::vector<Point>& points, std::size_t buckets,
                                     Merge merge) {
  if (buckets == 0 || points.size() <= buckets) return points;
  const TimeBuckets b(points.front().t, points.back().t, buckets);
  std::vector<Point> out;
  out.reserve(buckets);
  std::size_t current = 0;
  for (const Point& p : points) {
    const std::size_t k = b.of(p.t);
    if (out.empty() || k != current) {
      out.push_back(p);
      current = k;
    } else {
      merge(out.back(), p);
    }
  }
  return out;
}

}  // namespace quad
