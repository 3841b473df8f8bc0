#include "quad/monitor/metrics.h"

#include <algorithm>
#include <cmath>

namespace quad {

SampleErrors errors(const VehicleSample& s) {
  SampleErrors e;
  e.err_p = (s.reference.p_W - s.truth.p_W).norm();
  e.err_p_obs = (s.truth.p_W - s.estimate.p_hat_W).norm();
  e.err_v_obs = (s.truth.v_W - s.estimate.v_hat_W).norm();
  const Quat dQ = s.truth.Q_WB.inverse() * s.setpoint.Q_d;
  e.dq_eta = dQ.eta;
  e.dq_eps = dQ.eps.norm();
  e.thrust = s.setpoint.thrust;
  e.tau_norm = s.actuator.tau_B.norm();
  return e;
}

void SignalAccumulator::add(double t, double value) {
  ++n_;
  sum_sq_ += value * value;
  max_ = std::max(max_, value);
  last_ = value;
  if (!(value <= tolerance_)) {
    settled_since_ = std::numeric_limits<double>::quiet_NaN();
  } else if (std::isnan(settled_since_)) {
    settled_since_ = t;
  }
}

SignalStats SignalAccumulator::stats() const {
  SignalStats s;
  s.final = last_;
  s.rms = n_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0;
  s.max = max_;
  s.settling_time = settled_since_;
  return s;
}

RunAccumulator::RunAccumulator() : RunAccumulator(Tolerances{}) {}

RunAccumulator::RunAccumulator(const Tolerances& tol)
    : err_p_(tol.err_p),
      err_p_obs_(tol.err_p_obs),
      err_v_obs_(tol.err_v_obs),
      dq_eps_(tol.dq_eps),
      thrust_(std::numeric_limits<double>::infinity()),
      tau_norm_(std::numeric_limits<double>::infinity()) {}

void RunAccumulator::add(const VehicleSample& s) {
  const SampleErrors e = errors(s);
  err_p_.add(s.t, e.err_p);
  err_p_obs_.add(s.t, e.err_p_obs);
  err_v_obs_.add(s.t, e.err_v_obs);
  dq_eps_.add(s.t, e.dq_eps);
  thrust_.add(s.t, e.thrust);
  tau_norm_.add(s.t, e.tau_norm);
  ++last_.samples;
  last_.t_end = s.t;
  last_.theta_hat_final = s.actuator.theta_hat;
}

RunSummary RunAccumulator::summary() const {
  RunSummary r = last_;
  r.err_p = err_p_.stats();
  r.err_p_obs = err_p_obs_.stats();
  r.err_v_obs = err_v_obs_.stats();
  r.dq_eps = dq_eps_.stats();
  r.thrust = thrust_.stats();
  r.tau_norm = tau_norm_.stats();
  return r;
}

}  // namespace quad
