// Tracking and observer errors of one sample, and statistics over a run (final, RMS, max,
// settling time). Shared by the reference runner and the distributed recorder so both report
// the same numbers. Pure: Eigen and std only.
#pragma once

#include <limits>

#include "quad/loop/vehicle_loop.h"

namespace quad {

struct SampleErrors {
  double err_p = 0.0;      // |p_d - p| [m]
  double err_p_obs = 0.0;  // |p - p_hat| [m]
  double err_v_obs = 0.0;  // |v - v_hat| [m/s]
  double dq_eta = 1.0;     // scalar part of Q^-1 (x) Q_d
  double dq_eps = 0.0;     // |vector part| of Q^-1 (x) Q_d
  double thrust = 0.0;     // T [N]
  double tau_norm = 0.0;   // |tau| [N m]
};

SampleErrors errors(const VehicleSample& s);

// Statistics of one signal over a run.
struct SignalStats {
  double final = 0.0;
  double rms = 0.0;
  double max = 0.0;
  // Time from which the signal stays <= the tolerance to the end [s]; NaN when it never does.
  double settling_time = std::numeric_limits<double>::quiet_NaN();
};

class SignalAccumulator {
 public:
  explicit SignalAccumulator(double tolerance = 0.0) : tolerance_(tolerance) {}
  void add(double t, double value);
  SignalStats stats() const;

 private:
  double tolerance_;
  long n_ = 0;
  double sum_sq_ = 0.0, max_ = 0.0, last_ = 0.0;
  double settled_since_ = std::numeric_limits<double>::quiet_NaN();
};

struct RunSummary {
  long samples = 0;
  double t_end = 0.0;
  SignalStats err_p, err_p_obs, err_v_obs, dq_eps, thrust, tau_norm;
  Vec3 theta_hat_final = Vec3::Zero();
};

// Accumulates a vehicle's summary; tolerances decide the settling times.
class RunAccumulator {
 public:
  struct Tolerances {
    double err_p = 0.05;      // [m]
    double err_p_obs = 0.01;  // [m]
    double err_v_obs = 0.05;  // [m/s]
    double dq_eps = 0.01;     // [-]
  };
  RunAccumulator();
  explicit RunAccumulator(const Tolerances& tol);
  void add(const VehicleSample& s);
  RunSummary summary() const;

 private:
  SignalAccumulator err_p_, err_p_obs_, err_v_obs_, dq_eps_, thrust_, tau_norm_;
  RunSummary last_;
};

}  // namespace quad
