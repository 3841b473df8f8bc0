// The recorder role: joins each vehicle's four recorded topics into whole steps, in step
// order (quad/monitor/sample_assembler.h), accumulates their summary (quad/monitor/metrics.h), and
// decides the lock-step flow control it reports to the plant.
//
// @system RecorderService
//   inputs:  truth, estimate, setpoint, actuator samples (out of their record_<topic> batches)
//   outputs: complete steps (to the CSV and the live views), recorder progress (lock-step:
//            the last step recorded, per vehicle)
//
// Lock-step: every step of every vehicle, from the first complete one; progress -1 once its
// feeds have matched (start(): the plant waits for this monitor from then on, not before: a
// monitor that cannot hear its feeds yet must not hold the loop), then every
// `progress_every` steps and at the last step. Real time: a step still incomplete once one
// `window` steps newer is complete is given up and counted (dropped()).
// Pure: Eigen and std only.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "quad/monitor/metrics.h"
#include "quad/monitor/sample_assembler.h"
#include "quad/roles/samples.h"

namespace quad::monitor {

class RecorderService {
 public:
  struct Outputs {
    std::function<void(unsigned id, const VehicleSample&)> record;
    std::function<void(unsigned id, long step)> progress;  // lock-step only
  };
  // `window`: real time, steps after which an incomplete step is given up.
  RecorderService(const roles::RoleSetup& setup, long window, long progress_every, Outputs out);

  // The feeds have matched: lock-step, progress -1 for every vehicle.
  void start();
  void on_truth(const roles::TruthSample& s);
  void on_estimate(const roles::EstimateSample& s);
  void on_setpoint(const roles::SetpointSample& s);
  void on_actuator(const roles::ActuatorSample& s);
  // Hands out every complete step, and reports progress; true once every vehicle is recorded
  // to its last step. Only the vehicles with a sample since the last call are looked at (a
  // step completes, and an old one is given up, only when a sample comes), in id order.
  bool poll();

  // A first truth sample came (the recording's wall time starts then).
  bool started() const { return started_; }
  bool done() const { return done_ == vehicles_.size(); }
  std::size_t vehicles_done() const { return done_; }
  long dropped() const;  // incomplete steps given up, all vehicles

  // Lock-step: the feeds (SampleAssembler part bits, over every vehicle) that have held a
  // vehicle's recording at one step for `after_ns` while newer steps came (Fast DDS 2.9
  // sometimes stops delivering to a reliable reader that joined late: the recorder then renews
  // that feed's reader, and the writer's history, which the plant's flow control keeps within
  // reach, comes again). A vehicle is reported again only after another `after_ns`. Real
  // time: always 0 (a step is given up after the window instead).
  unsigned stalled_feeds(std::int64_t steady_ns, std::int64_t after_ns);

  struct VehicleRecord {
    SampleAssembler assembler;
    RunAccumulator stats;
    long first_written = -1;
    long last_written = -1;
    long last_reported = -1;
    bool done = false;
    long watched_step = -1;          // stalled_feeds: the step held up
    std::int64_t watched_since = 0;  // since when [steady ns]
    bool touched = false;            // a sample since the last poll (in touched_)
  };
  const std::map<unsigned, VehicleRecord>& vehicles() const { return vehicles_; }

 private:
  // The vehicle's record, marked for the next poll (nullptr for a vehicle not here).
  VehicleRecord* touch(unsigned id);
  roles::RoleSetup setup_;
  long progress_every_;
  Outputs out_;
  std::map<unsigned, VehicleRecord> vehicles_;
  std::vector<std::pair<unsigned, VehicleRecord*>> touched_;  // since the last poll
  std::size_t done_ = 0;
  bool started_ = false;
};

}  // namespace quad::monitor
