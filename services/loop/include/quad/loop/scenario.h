// A scenario as data: the vehicles (plant, initial state, controller gains, trajectory, limits)
// and the step size. Loaded and validated by quad/scenario/scenario_loader.h; defaults below are
// the paper's Section 5 (Table 1). Pure: Eigen and std only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quad/attitude_controller/attitude_controller.h"
#include "quad/attitude_controller/attitude_law.h"
#include "quad/faults/link_fault.h"
#include "quad/observer/observer.h"
#include "quad/observer/velocity_estimator.h"
#include "quad/plant/environment.h"
#include "quad/plant/failsafe.h"
#include "quad/plant/plant_model.h"
#include "quad/plant/rigid_body.h"
#include "quad/plant/sensors.h"
#include "quad/position_controller/position_controller.h"
#include "quad/trajectory/trajectory.h"

namespace quad {

struct VehicleConfig {
  int id = 0;                         // vehicle_id, >= 0, unique in a scenario
  RigidBodyParams plant;              // the true vehicle
  std::optional<RotorParams> rotors;  // its rotors; none: the ideal actuator (the paper)
  EnvironmentParams environment;      // wind and disturbances; none: still air (the paper)
  SensorParams sensors;               // rates, latencies, noise; default ideal (the paper)
  RigidBodyState initial;             // plant state at t = 0
  ObserverParams observer;            // L1, L2 and the controller's nominal mass
  ObserverState observer_initial;     // p_hat(0), v_hat(0)
  VelocitySourceChoice velocity;      // the position loop's velocity; default the observer
  PositionParams position;            // K1, K2, filter, limits
  AttitudeParams attitude;            // K_xi, k_eps, Gamma
  AttitudeState attitude_initial;     // theta_hat(0)
  AttitudeLawChoice attitude_law;     // the inner loop; default the paper's adaptive law
  TrajectorySpec trajectory;
};

// Whether the vehicle's plant integrates with surroundings (environment.h): wind, drag or
// disturbances; without them it integrates exactly the paper's equations.
bool has_surroundings(const VehicleConfig& v);

// A sensor reading as the velocity estimator takes it (R_WB from the measured attitude).
EstimatorInput estimator_input(const SensorReading& m);

// Rates of the real-time mode (the lock-step mode and the reference use `dt` for everything).
struct RealtimeConfig {
  double physics_dt = 0.001;  // plant integration step on the wall clock [s], > 0
  double control_dt = 0.002;  // sensor/control period [s], a whole multiple of physics_dt
  int deadline_periods = 3;   // DDS deadline of the loop topics, in control periods, >= 1
  // A command later than this (measurement to its first effect, faults injected on purpose
  // excluded) is late; when most are, the loop could not keep real time and the plant ends the
  // run in the failsafe [s], in (0, 1]; 0: three quarters of the inner loop's delay margin (the plant's
  // loop keeping, quad/roles/loop_keeping.h).
  double lateness_bound_s = 0.0;
  FailsafeConfig failsafe;  // the plant's, on stale actuator commands (quad/plant/failsafe.h)
};

enum class Mode { Lockstep, Realtime };

struct Scenario {
  std::string name;
  double dt = 0.001;     // step of plant and controllers [s], > 0
  double duration = 40;  // [s], > 0
  RealtimeConfig realtime;
  std::vector<VehicleConfig> vehicles;
  // Faults injected from the start (quad/faults/link_fault.h; real time only for loss), and their
  // seed: the same seed gives the same faults.
  std::vector<FaultRule> faults;
  std::uint64_t fault_seed = 1;
  // The seed of the vehicles' random models (turbulence; each vehicle's environment carries it).
  std::uint64_t seed = 1;
  // Lock-step: wall seconds without a step of any vehicle after which the plant ends the run
  // as stalled, naming what each vehicle waits for [s], > 0.
  double stall_timeout = 10.0;
  // The verdict: a vehicle converged when its final |p_d - p| is at most this [m], > 0.
  double converge_within = 0.5;

  // Number of steps after t = 0; samples are recorded at k = 0 .. steps().
  long steps() const;
  // The controllers' step in a mode: dt (lock-step) or realtime.control_dt.
  double control_dt(Mode mode) const { return mode == Mode::Lockstep ? dt : realtime.control_dt; }
  // Control steps after t = 0 in a mode.
  long control_steps(Mode mode) const;
};

}  // namespace quad
