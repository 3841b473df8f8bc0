// Joins one vehicle's four topic samples of a step (truth, estimate, setpoint, actuator) into
// the VehicleSample that the reference runner produces directly, and hands them out in step
// order. Lock-step: waits for every step (window 0) from the first complete one (a monitor
// that joined late starts where its feeds' histories overlap). Real time: a step still
// incomplete when a step `window` or more steps newer is complete is dropped and counted (lost
// samples); so is one `max_pending` or more steps older than the newest step any part came
// for (a feed that stopped for good, a dead controller without a standby, completes no step
// again: without this bound every later step would stay pending, the memory unbounded).
// Pure: Eigen and std only.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "quad/loop/vehicle_loop.h"

namespace quad {

class SampleAssembler {
 public:
  // Real time's `max_pending` default: twice the recorder's feed queue in steps (32 batches of
  // 32 steps, quad_qos.xml realtime_record_reader), so a part that far behind the newest has
  // left its reader's history. About 1.6 MiB a vehicle at most.
  static constexpr long kMaxPending = 2048;
  explicit SampleAssembler(long window = 0, long max_pending = kMaxPending)
      : window_(window), max_pending_(max_pending) {}

  void add_truth(long step, double t, const RigidBodyState& x, const PlantTruth& plant = {});
  void add_estimate(long step, const ObserverOutput& e);
  void add_setpoint(long step, const PositionOutput& sp, const TrajectorySample& ref);
  void add_actuator(long step, const AttitudeOutput& a);

  // The complete samples, oldest first (each once).
  std::vector<VehicleSample> pop_complete();
  // The end of the feeds (a recording read back): every complete step still pending, oldest
  // first; the incomplete ones are given up and counted in dropped().
  std::vector<VehicleSample> pop_remaining();

  long dropped() const { return dropped_; }  // incomplete steps given up (real time)
  long skipped_at_start() const { return skipped_at_start_; }  // lock-step, joined late
  long pending() const { return static_cast<long>(parts_.size()); }
  long next_step() const { return next_; }  // lock-step: the step it waits for
  // Which parts the oldest pending step lacks, e.g. "step 12 lacks estimate, actuator".
  std::string waiting_for() const;

  // The parts of a step, as bits.
  static constexpr unsigned kTruth = 1, kEstimate = 2, kSetpoint = 4, kActuator = 8;
  // The parts the oldest pending step lacks while a newer step has already come (so its
  // feeds are flowing for the others): the feeds that hold the recording up; 0 otherwise.
  unsigned stalling_parts() const;
  // The oldest step pending (-1: none).
  long oldest_pending() const { return parts_.empty() ? -1 : parts_.begin()->first; }

 private:
  struct Parts {
    VehicleSample s;
    unsigned have = 0;  // bits: truth, estimate, setpoint, actuator
  };
  Parts& at(long step);
  // Adds `part` to the step's parts, noting the newest complete step.
  void mark(long step, Parts& p, unsigned part);
  long window_, max_pending_;
  long next_ = 0;  // no step below this is handed out again
  long dropped_ = 0;
  long skipped_at_start_ = 0;
  bool handed_out_ = false;
  long newest_complete_ = -1;  // the newest step that was ever complete (-1: none)
  long newest_ = -1;           // the newest step a part came for (-1: none)
  std::map<long, Parts> parts_;
};

}  // namespace quad
