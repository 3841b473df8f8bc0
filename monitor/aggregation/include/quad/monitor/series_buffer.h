// A vehicle's history for the live charts: one point per `dt` of simulation time (errors and
// the top-down position against the reference), at most `capacity` points: when full, every
// other point is dropped and dt doubles, so the whole run stays, at a coarser step.
// Pure: std only.
#pragma once

#include <cstddef>
#include <vector>

namespace quad {

struct SeriesPoint {
  double t = 0.0;  // [s]
  double err_p = 0.0, err_p_obs = 0.0, err_v_obs = 0.0, dq_eps = 0.0;
  double x = 0.0, y = 0.0, x_d = 0.0, y_d = 0.0;  // p_W and p_d_W, horizontal [m]
};

class SeriesBuffer {
 public:
  explicit SeriesBuffer(double dt = 0.02, std::size_t capacity = 2000) : dt_(dt), cap_(capacity) {}
  // Keeps the point if it is at least dt after the last one kept.
  void add(const SeriesPoint& p);
  const std::vector<SeriesPoint>& points() const { return points_; }
  // The points with t > since.
  std::vector<SeriesPoint> since(double t) const;
  double dt() const { return dt_; }

 private:
  double dt_;
  std::size_t cap_;
  std::vector<SeriesPoint> points_;
};

}  // namespace quad
