// The observer role: the Luenberger observer of eq. (4) (quad/observer/observer.h), or the
// vehicle's other velocity source (quad/observer/velocity_estimator.h), for a set of vehicles,
// and every decision its process makes about when to use which sample.
//
// @system ObserverService
//   inputs:  measurement (p, Q of step k, which are new samples; v from a velocity sensor),
//            actuator (the thrust applied at step k)
//   outputs: estimate (p_hat, v_hat of step k and the terms the position loop needs for
//            u_dot), events
//
// Lock-step: estimate_k on measurement_k; advance to k+1 on actuator_k (vehicle_loop.h, steps
// 2 and 5). The inputs come from two writers, so measurement_{k+1} may come before
// actuator_k: they wait in a per-vehicle inbox and are used in step order. A sample more than
// one step ahead is a broken loop (std::runtime_error).
// Real time: the same on arrival. Missed steps (lost samples, a stalled process) are caught
// up one control period at a time with the held measurement and thrust: one Euler step over
// the whole gap is unstable beyond 2 / 10 s = 0.2 s with the Table 1 gains (error poles at
// -6 and -10 1/s on z). Once the actuator link has been silent for the failsafe's timeout, the
// plant flies the vehicle on its failsafe (quad/plant/failsafe.h), and the thrust used is the
// failsafe law's on the estimate, with the observer's nominal mass. A vehicle that joins a
// flight under way (a restart) starts at the measured position, at rest. A repeated
// measurement (the plant repeats step 0 until the loop is closed) is answered with the same
// estimate.
// Pure: Eigen and std only.
#pragma once

#include <array>

#include "quad/common/vehicle_slots.h"
#include "quad/observer/velocity_estimator.h"
#include "quad/roles/samples.h"

namespace quad::roles {

class ObserverService {
 public:
  struct Outputs {
    // `fresh`: a new step (the recording takes it); false for a repeat of the last one.
    std::function<void(const EstimateSample&, bool fresh)> estimate;
    EventSink event;
  };
  ObserverService(const RoleSetup& setup, Outputs out);

  void on_measurement(const MeasurementSample& m, std::int64_t steady_ns);
  void on_actuator(const ActuatorSample& a, std::int64_t steady_ns);

  // A step >= 1 was handled (the loop is closed; deadline misses count from then on).
  bool stepping() const { return stepping_; }
  std::size_t vehicles_done() const { return done_; }
  bool done() const { return done_ == vehicles_.size(); }
  // Times a vehicle's thrust switched to the failsafe law's (real time).
  long failsafe_entries() const;
  // The observer state of a vehicle (tests).
  ObserverState state(unsigned id) const { return vehicles_.at(id).estimator.state(); }
  // Per vehicle, for the status file: times its thrust switched to the failsafe law's, and
  // the step at which it joined a flight under way (-1: from the start).
  struct VehicleStatus {
    unsigned id;
    long failsafe_entries, joined_at;
  };
  std::vector<VehicleStatus> vehicle_status() const;

 private:
  // A lock-step inbox of one input: the steps next and next + 1, the only ones check_order
  // lets in (a map would allocate a node per vehicle and step). The first sample of a step is
  // kept, a repeat ignored.
  template <typename T>
  struct StepInbox {
    std::array<long, 2> step{-1, -1};
    std::array<T, 2> value{};
    void put(long k, const T& x) {
      long& s = step[static_cast<std::size_t>(k & 1)];
      if (s == k) return;
      s = k;
      value[static_cast<std::size_t>(k & 1)] = x;
    }
    const T* find(long k) const {
      const auto i = static_cast<std::size_t>(k & 1);
      return step[i] == k ? &value[i] : nullptr;
    }
    void erase(long k) {
      long& s = step[static_cast<std::size_t>(k & 1)];
      if (s == k) s = -1;
    }
  };
  struct Vehicle {
    // `dt`: the control step.
    Vehicle(const VehicleConfig& c, const RigidBodyParams& body, double dt)
        : config(c),
          nominal(body),
          estimator(c.velocity, c.observer, c.observer_initial,
                    period_steps(c.sensors.position, dt)) {}
    VehicleConfig config;
    RigidBodyParams nominal;  // the plant's parameters with the observer's mass and gravity
    VelocityEstimator estimator;
    long next = 0;         // lock-step: the step expected next
    long meas_step = -1;   // step of the held measurement (-1: none)
    bool pending = false;  // held measurement not yet used to advance the state
    SensorReading meas;
    double last_thrust = 0.0;           // [N]
    std::int64_t last_actuator_ns = 0;  // real time: when the last thrust came
    bool commanded = false;
    FailsafePhase failsafe = FailsafePhase::Off;
    long failsafe_entries = 0;
    long joined_at = -1;
    bool done = false;
    EstimateSample last_out;              // repeated for a repeated measurement
    StepInbox<SensorReading> early_meas;  // lock-step inbox
    StepInbox<double> early_thrust;       // lock-step inbox [N]
  };
  double thrust_now(unsigned id, Vehicle& v, std::int64_t steady_ns);
  void advance(Vehicle& v, double thrust);
  void publish(unsigned id, Vehicle& v, long k, const SensorReading& m);
  void mark_done(Vehicle& v, long k);
  void run_inbox(unsigned id, Vehicle& v);
  void check_order(unsigned id, const Vehicle& v, long k, const char* what) const;
  void say(Event::Level level, const std::string& text) const;

  RoleSetup setup_;
  Outputs out_;
  VehicleSlots<Vehicle> vehicles_;  // by id (quad/common/vehicle_slots.h)
  std::size_t done_ = 0;
  bool stepping_ = false;
};

}  // namespace quad::roles
