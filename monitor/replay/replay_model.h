// A finished run in the dashboard: its run.mcap shown up to a time cursor, the monitor's
// aggregation (fleet_monitor.h) fed with the run in time order — the samples by (t, vehicle),
// the link reports at their simulation time (links.csv's t) and the events at the simulation
// time of their wall stamp (interpolated between the link reports'). At the end of the run the
// view is the live monitor's last one: the final errors of summary.json.
//
// Streamed, in memory bounded whatever the run's length: the file is read once through at the
// start (mcap_playback.h: counts, the vehicles, the events, each link report's (wall, t), and
// how late a step comes in the file after a newer one of another vehicle: `lateness`), then
// read again as the cursor moves forward, the steps held only while a step of an earlier time
// could still follow (a heap of at most `lateness` worth of steps), and from the start again
// when it moves back (the monitor's state, the run's max and its charts, needs every step from
// the first). What stays in memory grows with the run only by its events and 16 bytes per
// link report (~1 per reading process and second), not by its steps (~800 B each).
// Thread-safe: the dashboard's threads read and seek it.
#pragma once

#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <queue>
#include <string>
#include <vector>

#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/fleet_monitor.h"
#include "quad/monitor/links_csv.h"
#include "quad/monitor/mcap_playback.h"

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
  // its footer), "dropped_steps", "lateness_s", "held_steps_max" (the most steps held at once
  // so far)}
  nlohmann::json info() const;

 private:
  void rebuild_to(double t);  // with the lock held
  void restart();             // with the lock held: the monitor empty, the file from its start

  struct Step {
    double t;
    unsigned id;
    VehicleSample sample;
  };
  struct Later {  // the heap's order: the earliest (t, vehicle) on top
    bool operator()(const Step& a, const Step& b) const {
      return a.t > b.t || (a.t == b.t && a.id > b.id);
    }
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
  std::size_t steps_ = 0;
  double t_end_ = 0.0;
  double lateness_ = 0.0;      // [s] the most a step's t is below a step before it in the file
  std::vector<Event> events_;  // by time

  mutable std::mutex mutex_;
  std::unique_ptr<FleetMonitor> monitor_;
  std::unique_ptr<dds::McapPlayback> playback_;  // the file as read so far
  bool file_done_ = false;
  double frontier_ = 0.0;                                     // the newest step's t read so far
  std::priority_queue<Step, std::vector<Step>, Later> held_;  // read, not yet fed
  std::deque<LinkRow> links_;                                 // read, not yet fed (by t)
  std::size_t held_max_ = 0, next_event_ = 0;
  long long wall_ns_ = 0;  // the newest link report fed (the links' ages are as of it)
  double at_ = 0.0;
  bool restart_ = true;  // the next rebuild starts over (at the start; after a read failed)
};

// Simulation time at wall stamp `wall_ns`, from the link reports' (wall_ns, t) pairs (sorted by
// wall_ns): linear between two, the nearest one's t outside them, 0 without any.
double sim_time_at(const std::vector<LinkRow>& by_wall, long long wall_ns);

}  // namespace quad
