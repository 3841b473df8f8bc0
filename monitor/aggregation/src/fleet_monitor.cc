#include "quad/monitor/fleet_monitor.h"

#include <algorithm>
#include <cmath>

namespace quad {
namespace {

SignalStatus of(const SignalWindow& w) { return {w.current(), w.rms(), w.max()}; }

bool finite(const VehicleSample& s) {
  const auto ok = [](const auto& m) { return m.allFinite(); };
  return ok(s.truth.p_W) && ok(s.truth.v_W) && ok(s.truth.w_B) && ok(s.truth.Q_WB.eps) &&
         std::isfinite(s.truth.Q_WB.eta) && ok(s.estimate.p_hat_W) && ok(s.estimate.v_hat_W) &&
         ok(s.actuator.tau_B) && ok(s.actuator.theta_hat) && std::isfinite(s.setpoint.thrust);
}

}  // namespace

FleetMonitor::Vehicle& FleetMonitor::vehicle(int id) {
  auto it = vehicles_.find(id);
  if (it == vehicles_.end()) it = vehicles_.emplace(id, Vehicle(cfg_.window_s)).first;
  return it->second;
}

void FleetMonitor::expect_vehicle(int id) { vehicle(id); }

void FleetMonitor::add(int id, const VehicleSample& s) {
  Vehicle& v = vehicle(id);
  if (v.step < 0) v.t_first = s.t;
  v.step = s.step;
  v.t = s.t;
  t_newest_ = std::max(t_newest_, s.t);
  if (!finite(s)) {
    v.non_finite = true;
    return;
  }
  const SampleErrors e = errors(s);
  v.err_p.add(s.t, e.err_p);
  v.err_p_obs.add(s.t, e.err_p_obs);
  v.err_v_obs.add(s.t, e.err_v_obs);
  v.dq_eta.add(s.t, e.dq_eta);
  v.dq_eps.add(s.t, e.dq_eps);
  v.thrust.add(s.t, e.thrust);
  v.tau_norm.add(s.t, e.tau_norm);
  for (int i = 0; i < 3; ++i) v.theta_hat[static_cast<std::size_t>(i)] = s.actuator.theta_hat(i);
  SeriesPoint p;
  p.t = s.t;
  p.err_p = e.err_p;
  p.err_p_obs = e.err_p_obs;
  p.err_v_obs = e.err_v_obs;
  p.dq_eps = e.dq_eps;
  p.x = s.truth.p_W.x();
  p.y = s.truth.p_W.y();
  p.z = s.truth.p_W.z();
  p.x_d = s.reference.p_W.x();
  p.y_d = s.reference.p_W.y();
  p.z_d = s.reference.p_W.z();
  p.dq_eta = e.dq_eta;
  p.theta_1 = s.actuator.theta_hat(0);
  p.theta_2 = s.actuator.theta_hat(1);
  p.theta_3 = s.actuator.theta_hat(2);
  p.thrust = e.thrust;
  p.tau_norm = e.tau_norm;
  v.series.add(p);
}

std::vector<SeriesPoint> FleetMonitor::series(int id, double since) const {
  auto it = vehicles_.find(id);
  return it == vehicles_.end() ? std::vector<SeriesPoint>{} : it->second.series.since(since);
}

void FleetMonitor::set_failsafe(int id, const std::string& phase, long entries) {
  Vehicle& v = vehicle(id);
  v.failsafe = phase;
  v.failsafe_entries = entries;
}

LinkStats FleetMonitor::report_link(const std::string& topic, const std::string& reader,
                                    int vehicle, const LinkStats& stats, long long received_ns) {
  Report& r = links_[{topic, reader, vehicle}];
  const LinkStats before = r.stats;
  r = Report{stats, received_ns};
  timeline_.add_link(topic, reader, vehicle, t_newest_, stats);
  return before;
}

void FleetMonitor::add_event(const std::string& topic, const std::string& text) {
  timeline_.add_mark(t_newest_, topic, text);
}

std::vector<FleetPoint> FleetMonitor::fleet_series(std::size_t buckets) const {
  std::vector<const std::vector<SeriesPoint>*> all;
  all.reserve(vehicles_.size());
  for (const auto& [id, v] : vehicles_) all.push_back(&v.series.points());
  return fleet_envelope(all, buckets);
}

VehicleStatus FleetMonitor::status(int id, const Vehicle& v) const {
  VehicleStatus s;
  s.id = id;
  s.step = v.step;
  s.t = v.t;
  s.err_p = of(v.err_p);
  s.err_p_obs = of(v.err_p_obs);
  s.err_v_obs = of(v.err_v_obs);
  s.dq_eta = of(v.dq_eta);
  s.dq_eps = of(v.dq_eps);
  s.thrust = of(v.thrust);
  s.tau_norm = of(v.tau_norm);
  s.theta_hat = v.theta_hat;
  s.diverged = v.non_finite || s.err_p.current > cfg_.diverged_err_p;
  s.failsafe = v.failsafe;
  s.failsafe_entries = v.failsafe_entries;
  // Settled: a whole window of samples, every one within its tolerance.
  s.settled =
      !s.diverged && v.step >= 0 && v.t - v.t_first >= cfg_.window_s &&
      v.err_p.window_max() <= cfg_.tol_err_p && v.err_p_obs.window_max() <= cfg_.tol_err_p_obs &&
      v.err_v_obs.window_max() <= cfg_.tol_err_v_obs && v.dq_eps.window_max() <= cfg_.tol_dq_eps;
  return s;
}

Snapshot FleetMonitor::snapshot(long long now_ns, bool finished) const {
  Snapshot snap;
  snap.finished = finished;
  FleetStatus& f = snap.fleet;
  double ss_p = 0, ss_po = 0, ss_vo = 0, ss_q = 0;
  const auto worst = [](SignalStatus& acc, const SignalStatus& s) {
    acc.current = std::max(acc.current, s.current);
    acc.max = std::max(acc.max, s.max);
  };
  for (const auto& [id, v] : vehicles_) {
    VehicleStatus s = status(id, v);
    ++f.vehicles;
    f.settled += s.settled ? 1 : 0;
    f.diverged += s.diverged ? 1 : 0;
    f.failsafe += s.failsafe != "off" ? 1 : 0;
    worst(f.err_p, s.err_p);
    worst(f.err_p_obs, s.err_p_obs);
    worst(f.err_v_obs, s.err_v_obs);
    worst(f.dq_eps, s.dq_eps);
    ss_p += s.err_p.rms * s.err_p.rms;
    ss_po += s.err_p_obs.rms * s.err_p_obs.rms;
    ss_vo += s.err_v_obs.rms * s.err_v_obs.rms;
    ss_q += s.dq_eps.rms * s.dq_eps.rms;
    snap.vehicles.push_back(s);
  }
  if (f.vehicles > 0) {
    const double n = f.vehicles;
    f.err_p.rms = std::sqrt(ss_p / n);
    f.err_p_obs.rms = std::sqrt(ss_po / n);
    f.err_v_obs.rms = std::sqrt(ss_vo / n);
    f.dq_eps.rms = std::sqrt(ss_q / n);
  }
  for (const auto& [key, r] : links_) {
    LinkStatus ls{std::get<0>(key), std::get<1>(key), std::get<2>(key), r.stats};
    // Its age now: the reader's at the report, plus the report's own (a reader that died
    // stops reporting; its links go stale too). Never stale once the run is over.
    const double report_age_s = 1e-9 * static_cast<double>(now_ns - r.received_ns);
    ls.stats.age_s = r.stats.age_s < 0.0 ? -1.0 : r.stats.age_s + report_age_s;
    ls.stats.stale = !finished && (ls.stats.age_s > cfg_.stale_after_s ||
                                   (r.stats.samples == 0 && report_age_s > cfg_.stale_after_s));
    f.lost += ls.stats.lost;
    f.deadline_missed += ls.stats.deadline_missed;
    f.liveliness_lost += ls.stats.liveliness_lost;
    for (int k = 0; k < kRejectionKinds; ++k) f.rejected.by_kind[k] += ls.stats.rejected.by_kind[k];
    f.stale_links += ls.stats.stale ? 1 : 0;
    snap.links.push_back(std::move(ls));
  }
  if (!host_of_.empty()) {
    std::vector<LinkSample> samples;
    for (const auto& l : snap.links)
      samples.push_back({l.topic, l.reader, l.vehicle, l.stats.latency_p50_us, l.stats.samples});
    snap.hosts = host_links(samples, host_of_);
  }
  return snap;
}

}  // namespace quad
