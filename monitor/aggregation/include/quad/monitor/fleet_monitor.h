// The live monitor's aggregation: per vehicle and for the fleet, the tracking and observer
// errors (current, RMS over a window, max over the run), settled or diverged; and the health
// of every link (topic, reading process, vehicle). Fed with the recorder's complete samples
// and with the link reports of the processes that read the loop topics; read as a Snapshot by
// the views (terminal, web). Pure: Eigen and std only.
#pragma once

#include <array>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "quad/inputs/link_health.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/host_links.h"
#include "quad/monitor/metrics.h"
#include "quad/monitor/series_buffer.h"
#include "quad/monitor/signal_window.h"
#include "quad/monitor/timeline.h"

namespace quad {

struct SignalStatus {
  double current = 0.0, rms = 0.0, max = 0.0;
};

struct VehicleStatus {
  int id = 0;
  long step = -1;  // latest complete step
  double t = 0.0;  // its time [s]
  SignalStatus err_p, err_p_obs, err_v_obs, dq_eta, dq_eps, thrust, tau_norm;
  std::array<double, 3> theta_hat{};  // [kg m^2]
  bool settled = false;               // every error within its tolerance over the whole window
  bool diverged = false;              // a non-finite value, or err_p beyond the divergence bound
  std::string failsafe = "off";       // the plant's failsafe phase: off, level, descend
  long failsafe_entries = 0;
};

struct FleetStatus {
  int vehicles = 0, settled = 0, diverged = 0, failsafe = 0;
  // current and max: the worst vehicle's; rms: sqrt(mean over vehicles of their RMS^2).
  SignalStatus err_p, err_p_obs, err_v_obs, dq_eps;
  long lost = 0, deadline_missed = 0, liveliness_lost = 0;
  int stale_links = 0;
  RejectCounts rejected;  // samples the loop's readers refused (input_guard.h), over all links
};

struct LinkStatus {
  std::string topic;
  std::string reader;  // the process that reads it ("observer", ...)
  int vehicle = 0;
  LinkStats stats;  // age_s: as of the snapshot (the report's age plus its own)
};

struct Snapshot {
  bool finished = false;                // the run is over: silence is not staleness
  std::vector<VehicleStatus> vehicles;  // by id
  FleetStatus fleet;
  std::vector<LinkStatus> links;  // by topic, then reader, then vehicle
  HostLinks hosts;                // latency between hosts (with set_hosts only)
};

class FleetMonitor {
 public:
  struct Config {
    double window_s = 1.0;         // RMS and settling window [s of simulation time]
    double tol_err_p = 0.05;       // [m]  (the tolerances of summary.json's settling times)
    double tol_err_p_obs = 0.01;   // [m]
    double tol_err_v_obs = 0.05;   // [m/s]
    double tol_dq_eps = 0.01;      // [-]
    double diverged_err_p = 50.0;  // [m]
    double stale_after_s = 0.5;    // [s] a link (or its reader's reports) silent this long
  };
  FleetMonitor() : FleetMonitor(Config{}) {}
  explicit FleetMonitor(const Config& c) : cfg_(c) {}

  // A vehicle the monitor expects (shown before its first sample).
  void expect_vehicle(int id);
  // The plant's failsafe phase for a vehicle ("off", "level", "descend") and how often it began.
  void set_failsafe(int id, const std::string& phase, long entries);
  // Where each (role, vehicle) runs (a deployment file's hosts): the snapshot then has the
  // latency between hosts and the clock check (host_links.h).
  void set_hosts(std::map<std::pair<std::string, int>, std::string> host_of) {
    host_of_ = std::move(host_of);
  }
  // A complete sample of a vehicle (steps in increasing order).
  void add(int id, const VehicleSample& s);
  // What `reader` reported of its link `topic` for `vehicle`, received at `received_ns`
  // (replaces its previous report, which it returns: default counts for a new link). The
  // timeline keeps it at the newest step's time.
  LinkStats report_link(const std::string& topic, const std::string& reader, int vehicle,
                        const LinkStats& stats, long long received_ns);

  // `finished`: the run is over (links are then not stale).
  Snapshot snapshot(long long now_ns, bool finished = false) const;
  // A vehicle's chart points after `since` [s] (empty for an unknown vehicle).
  std::vector<SeriesPoint> series(int id, double since) const;
  // An event of the run (the event log's topic and text), marked at the newest step's time.
  void add_event(const std::string& topic, const std::string& text);
  // Link health over time and the event marks (timeline.h).
  const Timeline& timeline() const { return timeline_; }
  // Every vehicle's errors in `buckets` points (series_buffer.h, fleet_envelope).
  std::vector<FleetPoint> fleet_series(std::size_t buckets) const;
  // The newest step's time over the vehicles [s] (0 before the first).
  double newest_t() const { return t_newest_; }

 private:
  struct Vehicle {
    explicit Vehicle(double w)
        : err_p(w), err_p_obs(w), err_v_obs(w), dq_eta(w), dq_eps(w), thrust(w), tau_norm(w) {}
    SignalWindow err_p, err_p_obs, err_v_obs, dq_eta, dq_eps, thrust, tau_norm;
    long step = -1;
    double t = 0.0, t_first = 0.0;
    std::array<double, 3> theta_hat{};
    bool non_finite = false;
    std::string failsafe = "off";
    long failsafe_entries = 0;
    SeriesBuffer series;
  };
  Vehicle& vehicle(int id);
  VehicleStatus status(int id, const Vehicle& v) const;

  Config cfg_;
  std::map<int, Vehicle> vehicles_;
  struct Report {
    LinkStats stats;
    long long received_ns = 0;
  };
  std::map<std::tuple<std::string, std::string, int>, Report> links_;
  std::map<std::pair<std::string, int>, std::string> host_of_;
  Timeline timeline_;
  double t_newest_ = 0.0;
};

}  // namespace quad
