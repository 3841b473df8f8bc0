// The recorder's 3D scene (quad/monitor/fleet_scene.h) written into run.mcap, and so served to
// Foxglove with the rest (foxglove_tap.h): each vehicle drawn at its rotors' arm length (0.2 m
// without rotors), its reference over the scenario's duration, a pose every 1/hz s of flight
// from its truth, redrawn when the plant's failsafe (plant_status) or a crash changes it;
// beside it, each vehicle's errors as its CSV has them (quad/monitor/metrics.h) on
// /vehicle_<id>/errors (quad.SampleErrors), at the same rate: what a plot of |dp| reads.
#pragma once

#include <map>

#include "QuadPubSubTypes.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/fleet_scene.h"
#include "quad/monitor/mcap_recording.h"
#include "quad/runtime/service.h"

namespace quad {

class SceneFeed {
 public:
  // `hz` > 0 (0: no SceneFeed).
  SceneFeed(const dds::ServiceSetup& S, double hz, dds::McapRecording& mcap);
  void truth(const quad_msgs::Truth& m, std::uint64_t log_time);
  void failsafe(unsigned vehicle, bool on, std::uint64_t log_time);
  // A vehicle's whole step (the recorder's rows): its errors, once per frame period.
  void sample(unsigned vehicle, const VehicleSample& s, std::uint64_t log_time);

 private:
  void write(const monitor::FleetScene::Message& m, std::uint64_t log_time);
  monitor::FleetScene scene_;
  dds::McapRecording& mcap_;
  double period_s_;
  std::map<unsigned, double> next_errors_t_;  // vehicle -> sample time of its next errors
};

}  // namespace quad
