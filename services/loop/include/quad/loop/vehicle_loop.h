// One vehicle's closed loop in a single process: the discrete-time order of a step, written
// down once. The distributed processes run the same sequence, message by message.
//
// Step k (t_k = k dt), with plant state x_k:
//   1. plant       -> measurement m_k = the sensors' reading of x_k (p, Q, w; sensors.h:
//                     the state itself with ideal sensors) and truth (x_k, also v_k)
//   2. observer    -> estimate_k = output(m_k)               (state from step k-1; the
//                     velocity source, velocity_estimator.h)
//   3. position    -> setpoint_k = update(estimate_k, p_d(t_k))  (T_k, Q_d, w_d, w_d_dot)
//   4. attitude    -> actuator_k = update(Q_m, w_m, setpoint_k)  (tau_k, theta_hat_k)
//   5. observer    <- update(m_k, T_k)                       (advance to k+1)
//   6. plant       <- x_{k+1} = RK4(x_k, T_k, tau_k, dt)     (zero-order hold; with the
//                     surroundings of step k, environment.h, drawn when truth_k is published)
// Pure: Eigen and std only.
#pragma once

#include <memory>
#include <optional>

#include "quad/loop/scenario.h"
#include "quad/plant/plant_model.h"

namespace quad {

// Everything that crosses a topic in step k, as a recorder sees it.
struct VehicleSample {
  long step = 0;
  double t = 0.0;              // [s]
  RigidBodyState truth;        // plant state x_k
  SensorReading measurement;   // what the sensors reported of x_k (the measurement topic)
  PlantTruth plant;            // rotor speeds, applied wrench, wind at t_k
  ObserverOutput estimate;     // estimate_k
  TrajectorySample reference;  // p_d(t_k) and derivatives
  PositionOutput setpoint;     // setpoint_k
  AttitudeOutput actuator;     // actuator_k (tau_k, theta_hat_k)
};

class VehicleLoop {
 public:
  VehicleLoop(const VehicleConfig& config, double dt);

  // Runs step k = step_index() and returns its sample; the loop is then at step k + 1.
  VehicleSample step();

  long step_index() const { return k_; }
  const RigidBodyState& plant_state() const { return x_.body; }
  // Steps whose command did not fit the rotor bounds (0 without rotors).
  long saturated_steps() const { return saturated_; }

 private:
  VehicleConfig config_;
  double dt_;
  long k_ = 0;
  PlantModel plant_;
  PlantModelState x_;
  long saturated_ = 0;
  std::optional<EnvironmentModel> environment_;  // wind, drag or disturbances
  Environment env_;                              // the surroundings of step k
  Wrench applied_;                               // acting on the body at t_k
  std::optional<SensorModel> sensors_;           // none: ideal sensors (the reading is the state)
  VelocityEstimator estimator_;                  // config.velocity (velocity_estimator.h)
  PositionController position_;
  std::unique_ptr<AttitudeLaw> attitude_;  // config.attitude_law (attitude_law.h)
};

}  // namespace quad
