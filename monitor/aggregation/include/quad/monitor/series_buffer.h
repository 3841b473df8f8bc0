// A vehicle's history for the live charts: one point per `dt` of simulation time (what the
// paper's Figs. 2-6 show), at most `capacity` points: when full, every other point is dropped
// and dt doubles, so the whole run stays, at a coarser step.
// Pure: std only.
#pragma once

#include <cstddef>
#include <vector>

namespace quad {

// The quantities of the paper's Figs. 2-6 at one time: errors (Fig. 3, 4), the position
// against the reference (Fig. 2), theta_hat (Fig. 5), thrust and torque (Fig. 6).
struct SeriesPoint {
  double t = 0.0;                                                      // [s]
  double err_p = 0.0, err_p_obs = 0.0, err_v_obs = 0.0, dq_eps = 0.0;  // [m], [m], [m/s], [-]
  double x = 0.0, y = 0.0, x_d = 0.0, y_d = 0.0;       // p_W and p_d_W, horizontal [m]
  double z = 0.0, z_d = 0.0;                           // and vertical [m]
  double dq_eta = 1.0;                                 // scalar part of the attitude error [-]
  double theta_1 = 0.0, theta_2 = 0.0, theta_3 = 0.0;  // theta_hat [kg m^2]
  double thrust = 0.0, tau_norm = 0.0;                 // [N], [N m]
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

// Reduces `points` to at most `buckets` over their time span (the chart's width in pixels):
// equal time buckets, each the bucket's last point with the highest errors in the bucket (a
// peak stays visible), the positions, theta_hat and inputs of that last point. Fewer points
// than buckets, or buckets 0, come back as they are.
std::vector<SeriesPoint> decimate(const std::vector<SeriesPoint>& points, std::size_t buckets);

// The fleet's errors in one line each, for fleets too large for a line per vehicle: over equal
// time buckets spanning every vehicle's points, each vehicle's highest error in the bucket, and
// over the vehicles with a point there their highest and their median.
struct FleetPoint {
  double t = 0.0;  // the bucket's latest point [s]
  double err_p_max = 0.0, err_p_median = 0.0, err_p_obs_max = 0.0, err_p_obs_median = 0.0;
  int vehicles = 0;  // with a point in the bucket
};
std::vector<FleetPoint> fleet_envelope(const std::vector<const std::vector<SeriesPoint>*>& vehicles,
                                       std::size_t buckets);

}  // namespace quad
