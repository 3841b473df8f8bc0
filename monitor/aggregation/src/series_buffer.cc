#include "quad/monitor/series_buffer.h"

#include <algorithm>

#include "quad/monitor/time_buckets.h"

namespace quad {

void SeriesBuffer::add(const SeriesPoint& p) {
  if (!points_.empty() && p.t < points_.back().t + dt_ - 1e-12) return;
  // Room for the capacity and the point over it, once; thinned in place, so that it stays that
  // (a thinned copy grew again by doubling: up to twice the points for a while).
  if (points_.capacity() < cap_ + 1) points_.reserve(cap_ + 1);
  points_.push_back(p);
  if (points_.size() <= cap_) return;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points_.size(); i += 2) points_[kept++] = points_[i];
  points_.resize(kept);
  dt_ *= 2.0;
}

std::vector<SeriesPoint> SeriesBuffer::since(double t) const {
  const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                   [](double v, const SeriesPoint& p) { return v < p.t; });
  return {it, points_.end()};
}

std::vector<SeriesPoint> decimate(const std::vector<SeriesPoint>& points, std::size_t buckets) {
  return reduce_to_buckets(points, buckets, [](SeriesPoint& kept, const SeriesPoint& p) {
    const SeriesPoint peak = kept;
    kept = p;
    kept.err_p = std::max(peak.err_p, p.err_p);
    kept.err_p_obs = std::max(peak.err_p_obs, p.err_p_obs);
    kept.err_v_obs = std::max(peak.err_v_obs, p.err_v_obs);
    kept.dq_eps = std::max(peak.dq_eps, p.dq_eps);
  });
}

namespace {

double median(std::vector<double>& v) {
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
  const double hi = v[n / 2];
  if (n % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2)));
}

}  // namespace

std::vector<FleetPoint> fleet_envelope(const std::vector<const std::vector<SeriesPoint>*>& vehicles,
                                       std::size_t buckets) {
  double t0 = 0.0, t1 = 0.0;
  bool any = false;
  for (const auto* v : vehicles) {
    if (v->empty()) continue;
    t0 = any ? std::min(t0, v->front().t) : v->front().t;
    t1 = any ? std::max(t1, v->back().t) : v->back().t;
    any = true;
  }
  if (!any || buckets == 0) return {};
  const TimeBuckets bucket(t0, t1, buckets);
  struct Bucket {
    double t = 0.0;
    std::vector<double> err_p, err_p_obs;  // one a vehicle: its highest in the bucket
  };
  std::vector<Bucket> b(buckets);
  for (const auto* v : vehicles) {
    std::size_t current = buckets;  // none yet
    for (const SeriesPoint& p : *v) {
      const std::size_t k = bucket.of(p.t);
      Bucket& q = b[k];
      q.t = std::max(q.t, p.t);
      if (k != current) {
        q.err_p.push_back(p.err_p);
        q.err_p_obs.push_back(p.err_p_obs);
        current = k;
      } else {
        q.err_p.back() = std::max(q.err_p.back(), p.err_p);
        q.err_p_obs.back() = std::max(q.err_p_obs.back(), p.err_p_obs);
      }
    }
  }
  std::vector<FleetPoint> out;
  for (Bucket& q : b) {
    if (q.err_p.empty()) continue;
    FleetPoint f;
    f.t = q.t;
    f.vehicles = static_cast<int>(q.err_p.size());
    f.err_p_max = *std::max_element(q.err_p.begin(), q.err_p.end());
    f.err_p_obs_max = *std::max_element(q.err_p_obs.begin(), q.err_p_obs.end());
    f.err_p_median = median(q.err_p);
    f.err_p_obs_median = median(q.err_p_obs);
    out.push_back(f);
  }
  return out;
}

}  // namespace quad
