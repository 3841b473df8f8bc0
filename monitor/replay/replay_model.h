// A finished run in the dashboard: its run.mcap read whole (quad/monitor/mcap_playback.h) and shown
// up to a time cursor, the monitor's aggregation (fleet_monitor.h) fed with the run in time
// order — the samples, the link reports at their simulation time (links.csv's t) and the events
// at the simulation time of their wall stamp (interpolated between the link reports'). At the
// end of the run the view is the live monitor's last one: the final errors of summary.json.
// Thread-safe: the dashboard's threads read and seek it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/fleet_monitor.h"
#include "quad/monitor/links_csv.h"

namespace quad {

class ReplayModel {
 public:
  // Reads `path`: a run folder (its run.mcap) or an .mcap file. Throws mcap::ReadError naming
  // the file and byte for damage, std::runtime_error for a missing file or one with no vehicle.
  explicit ReplayModel(const std::filesystem::path& path);

  double t_end() const { return t_end_; }
  // Moves the cursor to `t` [s] (clamped to [0, t_end]); the views below show the run up to
  // it. Returns where it is.
  double seek(double t);

  Snapshot snapshot() const;
  std::vector<SeriesPoint> series(int id, double since) const;
  std::vector<FleetPoint> fleet_series(std::size_t buckets) const;
  std::vector<LinkSeries> link_series(int vehicle, double since) const;  // -1: the fleet's
  std::vector<Mark> marks(double since) const;
  // {"path", "scenario", "mode", "t_end", "at", "vehicles", "steps", "complete" (the file had
  // its footer), "dropped_steps"}
  nlohmann::json info() const;

 private:
  void rebuild_to(double t);  // with the lock held

  struct Step {
    double t;
    unsigned id;
    VehicleSample sample;
  };
  struct Event {
    double t;
    std::string topic, text;
  };
  std::filesystem::path file_;
  std::string scenario_, mode_;
  bool complete_ = false;
  long dropped_ = 0;
  std::vector<unsigned> ids_;
  std::vector<Step> steps_;     // by time, then vehicle
  std::vector<LinkRow> links_;  // by time
  std::vector<Event> events_;   // by time
  double t_end_ = 0.0;

  mutable std::mutex mutex_;
  std::unique_ptr<FleetMonitor> monitor_;
  std::size_t next_step_ = 0, next_link_ = 0, next_event_ = 0;
  long long wall_ns_ = 0;  // the newest link report fed (the links' ages are as of it)
  double at_ = 0.0;
};

// Simulation time at wall stamp `wall_ns`, from the link reports' (wall_ns, t) pairs (sorted by
// wall_ns): linear between two, the nearest one's t outside them, 0 without any.
double sim_time_at(const std::vector<LinkRow>& by_wall, long long wall_ns);

}  // namespace quad
