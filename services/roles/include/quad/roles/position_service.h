// The position-controller role: the outer loop of eqs. (7)-(11)
// (quad/position_controller/position_controller.h) for a set of vehicles, flying the trajectory
// each vehicle's mission gives.
//
// @system PositionService
//   inputs:  estimate (step k), mission (a vehicle's trajectory, or a refused one)
//   outputs: setpoint (T, Q_d, w_d, w_d_dot, p_d, v_d of step k), events
//
// A vehicle flies only once its mission is in: an estimate that comes first is held (the
// newest) and computed when the mission arrives; a new mission replaces the trajectory.
// Lock-step: an estimate ahead of the step expected is a broken loop (std::runtime_error).
// Real time: a repeated estimate (step 0 while the loop closes) is answered with the same
// setpoint.
// Pure: Eigen and std only.
#pragma once

#include <optional>

#include "quad/common/vehicle_slots.h"
#include "quad/position_controller/position_controller.h"
#include "quad/roles/samples.h"

namespace quad::roles {

class PositionService {
 public:
  struct Outputs {
    // `fresh`: a new step (the recording takes it); false for a repeat of the last one.
    std::function<void(const SetpointSample&, bool fresh)> setpoint;
    EventSink event;
  };
  PositionService(const RoleSetup& setup, Outputs out);

  // A vehicle's mission: its trajectory, or nothing when the sample was refused (an unknown
  // kind or invalid numbers: quad/dds/codec.h valid_mission); `kind` names it then.
  void on_mission(unsigned vehicle_id, const std::optional<TrajectorySpec>& spec, unsigned kind);
  void on_estimate(const EstimateSample& e);

  // The vehicles still without a valid mission, as "0,3" ("" when every one has its own).
  std::string missing_missions() const;
  // Per vehicle, for the status file: whether its mission came, and its last step computed.
  struct VehicleStatus {
    unsigned id;
    bool mission;
    long last_step;
  };
  std::vector<VehicleStatus> vehicle_status() const;
  bool stepping() const { return stepping_; }
  std::size_t vehicles_done() const { return done_; }
  bool done() const { return done_ == vehicles_.size(); }

 private:
  struct Vehicle {
    explicit Vehicle(const VehicleConfig& c) : controller(c.position) {}
    PositionController controller;
    std::optional<TrajectorySpec> trajectory;  // from the mission
    std::optional<EstimateSample> held;        // waiting for the mission
    long next = 0;                             // lock-step: step expected next
    long last = -1;                            // last step computed
    SetpointSample last_out;                   // repeated for a repeated estimate
    bool done = false;
  };
  void compute(Vehicle& v, const EstimateSample& e);
  void say(Event::Level level, const std::string& text) const;

  RoleSetup setup_;
  Outputs out_;
  VehicleSlots<Vehicle> vehicles_;  // by id (quad/common/vehicle_slots.h)
  std::size_t done_ = 0;
  bool stepping_ = false;
};

}  // namespace quad::roles
