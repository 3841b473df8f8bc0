// The attitude-controller role: each vehicle's inner loop (its attitude_law: the paper's adaptive
// law of eqs. (13)-(19) by default, or another of quad/attitude_controller/attitude_law.h) for a
// set of vehicles, and when its process commands.
//
// @system AttitudeService
//   inputs:  measurement (Q, w of step k), setpoint (T, Q_d, w_d, w_d_dot of step k)
//   outputs: actuator (T, tau, theta_hat of step k, stamped with this writer's ownership
//            strength), events
//
// Lock-step: actuator_k once both inputs of step k are in; an input ahead of the step
// expected is a broken loop (std::runtime_error).
// Real time: a step is computed as soon as the first of its inputs comes, with the newest of
// the other: on its measurement, with the newest setpoint, as PX4's rate controller runs on
// each gyro sample with the newest setpoint it has (the previous step's, as a step's setpoint
// needs its measurement to pass the observer and the position controller first), or on its
// setpoint if its measurement never came, with the newest measurement. So the inner loop
// needs only its own two links for a command to reach the plant, not the outer chain's
// three. Each step once; a setpoint that comes after its step was computed is kept as the
// newest. Steps computed with a setpoint older than the previous step's (one lost or late on
// the outer chain) are counted per vehicle (held_setpoint). The stale-input rule: an input whose
// link has been silent for more than a deadline (dead, not merely late: a delayed link still
// delivers at the full rate; the setpoint's, a step older by design, for a deadline and a
// period) is not combined with the other one; no command then, so that the
// plant's failsafe takes over rather than a command computed on old data. A repeated setpoint
// (step 0 while the loop closes) is answered with the same command. A command that is not
// finite is never sent (said once per vehicle).
// Pure: Eigen and std only.
#pragma once

#include <memory>

#include "quad/attitude_controller/attitude_law.h"
#include "quad/common/vehicle_slots.h"
#include "quad/roles/samples.h"

namespace quad::roles {

class AttitudeService {
 public:
  struct Outputs {
    // `fresh`: a new step (the recording takes it); false for a repeat of the last one.
    std::function<void(const ActuatorSample&, bool fresh)> actuator;
    EventSink event;
  };
  // `strength`: the ownership strength stamped in every command (owner_arbiter.h).
  AttitudeService(const RoleSetup& setup, std::uint32_t strength, Outputs out);

  void on_measurement(const MeasurementSample& m, std::int64_t steady_ns);
  void on_setpoint(const SetpointSample& sp, std::int64_t steady_ns);

  bool stepping() const { return stepping_; }
  std::size_t vehicles_done() const { return done_; }
  bool done() const { return done_ == vehicles_.size(); }
  // Steps not commanded because an input was stale (real time).
  long stale_skipped() const { return stale_total_; }
  // Steps computed with a setpoint older than the previous step's (real time).
  long held_setpoint() const { return held_total_; }
  bool stale(unsigned id) const { return vehicles_.at(id).stale; }
  // Per vehicle, for the status file: steps not commanded on a stale input, times an input
  // went stale, steps computed with an older setpoint, and whether a non-finite command was
  // held back.
  struct VehicleStatus {
    unsigned id;
    long stale_skipped, stale_episodes, stale_longest;  // steps; episodes; steps
    long held_setpoint;                                 // steps
    bool non_finite;
  };
  std::vector<VehicleStatus> vehicle_status() const;

 private:
  struct Vehicle {
    explicit Vehicle(const VehicleConfig& c)
        : controller(make_attitude_law(c.attitude_law, c.attitude, c.attitude_initial)) {}
    std::unique_ptr<AttitudeLaw> controller;  // c.attitude_law (attitude_law.h)
    long meas_step = -1, sp_step = -1;
    RigidBodyState meas;
    SetpointSample sp;
    long next = 0;            // lock-step: step expected next
    long last = -1;           // last step computed
    ActuatorSample last_out;  // repeated for a repeated setpoint
    bool done = false;
    bool reported_non_finite = false;
    bool stale = false;      // real time: an input silent for more than a deadline
    long stale_skipped = 0;  // in the current stale episode
    long stale_total = 0;    // over the run
    long stale_episodes = 0;
    long stale_longest = 0;               // steps of the longest episode
    long held_setpoint = 0;               // steps computed with a setpoint 2+ steps old
    bool last_held = false;               // the last step computed without its own setpoint
    std::int64_t meas_ns = 0, sp_ns = 0;  // arrival of the latest ones (steady)
  };
  // Computes step k with the newest measurement and setpoint.
  void compute(unsigned id, Vehicle& v, long k, std::int64_t steady_ns);
  void check_order(unsigned id, const Vehicle& v, long k, const char* what) const;
  void say(Event::Level level, const std::string& text) const;

  RoleSetup setup_;
  std::uint32_t strength_;
  Outputs out_;
  std::int64_t stale_after_ns_;
  std::int64_t sp_period_ns_;       // real time: a control period, the setpoint's expected age
  VehicleSlots<Vehicle> vehicles_;  // by id (quad/common/vehicle_slots.h)
  std::size_t done_ = 0;
  bool stepping_ = false;
  long stale_total_ = 0;
  long held_total_ = 0;
};

}  // namespace quad::roles
