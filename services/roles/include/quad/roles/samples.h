// What the role services (plant, observer, position and attitude controllers) take and give:
// the loop's samples as library structs, the time they are handled at, and the events a
// process logs. No DDS type appears here: the process that runs a service converts between
// these and the messages of idl/Quad.idl (quad/dds/codec.h) and does the I/O.
//
// Times are nanoseconds on the steady clock (`steady_ns`: ages, timeouts) or on the wall clock
// (`wall_ns`: send stamps, latencies), passed in by the caller, so that a test drives them.
// Pure: Eigen and std only.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "quad/loop/scenario.h"

namespace quad::roles {

// Which vehicle, which step, which time a sample is of.
struct Stamp {
  unsigned vehicle_id = 0;
  long step = 0;
  double t = 0.0;  // [s] simulation time of the step
};

struct MeasurementSample {  // plant -> observer, attitude controller: a sensor reading
  Stamp stamp;
  RigidBodyState x;                   // p, Q, w; v from a velocity sensor, else zero
  std::uint32_t fresh = kFreshIdeal;  // channels with a new sample (quad/plant/sensors.h)
};

struct TruthSample {  // plant -> recorder (the whole state)
  Stamp stamp;
  RigidBodyState x;
  PlantTruth plant;  // rotor speeds, applied wrench, wind (quad/plant/plant_model.h)
};

struct EstimateSample {  // observer -> position controller
  Stamp stamp;
  ObserverOutput estimate;
};

struct SetpointSample {  // position controller -> attitude controller
  Stamp stamp;
  PositionOutput setpoint;
  TrajectorySample reference;  // p_d, v_d (a_d, j_d are not carried on the wire)
};

struct ActuatorSample {  // attitude controller -> plant, observer
  Stamp stamp;
  double thrust = 0.0;         // [N]
  AttitudeOutput output;       // tau_B, theta_hat
  std::uint32_t strength = 0;  // the writer's ownership strength
};

struct PlantStatusSample {  // plant -> monitor: a failsafe phase change (real time)
  unsigned vehicle_id = 0;
  FailsafePhase phase = FailsafePhase::Off;
  long failsafe_entries = 0;
  double command_age_s = 0.0;
};

// Something a process says in its log (the service decides it; the process prints it).
struct Event {
  enum class Level { Debug, Info, Warn, Error };
  Level level = Level::Info;
  std::string text;
};
using EventSink = std::function<void(const Event&)>;

// What a role service needs of the scenario and of the process's options.
struct RoleSetup {
  Mode mode = Mode::Lockstep;
  double control_dt = 0.0;              // [s]
  long last_step = 0;                   // control steps 0 .. last_step
  double deadline_s = 0.0;              // loop-topic deadline [s]: real time only
  RealtimeConfig realtime;              // physics_dt, the failsafe
  std::vector<VehicleConfig> vehicles;  // the ones this process serves, in id order
  bool lockstep() const { return mode == Mode::Lockstep; }
};

// Real time: the step of a controller after a gap. The time since its last step, but at most
// a deadline: a longer gap (a stalled process) is not integrated in one forward-Euler step of
// the filters and the adaptation, which would be unstable beyond a few hundred ms, on stale
// inputs. Lock-step, and the first step: the control period.
double control_step(const RoleSetup& s, long k, long last);

}  // namespace quad::roles
