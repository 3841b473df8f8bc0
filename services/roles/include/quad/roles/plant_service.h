// The plant role: the rigid bodies of eqs. (1)-(2) (quad/plant/rigid_body.h) of a set of vehicles,
// and every decision its process makes about stepping them.
//
// @system PlantService
//   inputs:  actuator (T, tau of step k), the recorders' progress (lock-step flow control)
//   outputs: measurement (the sensors' reading of step k: p, Q, w, and v only from a velocity
//            sensor; quad/plant/sensors.h) and truth (p, v, Q, w) of step k, plant status
//            (the failsafe's phase changes), events
//
// Lock-step (step()): a vehicle whose command for its step k is in integrates to k + 1 and
// publishes it (vehicle_loop.h, steps 1 and 6), unless the recording's flow control
// (record_flow.h) holds it; a command of another step is a broken loop (std::runtime_error).
// The vehicle is done once the command of the last step is in.
// Real time (physics_tick(), publish_step()): every physics_dt on the wall clock each vehicle
// integrates with its last command held (zero-order hold: a command acts from the next tick
// on); every control period the plant publishes. A vehicle stays at its initial state until
// its first command arrives. A command older than the failsafe's timeout hands the vehicle to
// the failsafe (quad/plant/failsafe.h: level at hover, then a slow descent) until a fresh one
// arrives; each phase change goes out on plant status. Each command's lateness on the plant's
// own clock goes to the loop keeping (quad/roles/loop_keeping.h): once the loop has fallen
// behind, every vehicle is in the failsafe for good (commands are no longer applied) and
// behind() says why; the process then ends the run.
// Both: a non-finite command is refused (the last good one held); a state beyond any flight's
// bounds (quad/plant/crash.h) is not taken: the vehicle has crashed, its last plausible state is
// held and it is done (published no more, its commands ignored, no failsafe; real time ends
// once every vehicle has crashed): the run's verdict is the crash. The digest folds every published
// state bit for bit (FNV-1a over its 64-bit words): two lock-step runs flew the same trajectories
// exactly when their digests agree. Pure: Eigen and std only.
#pragma once

#include <array>
#include <optional>

#include "quad/common/vehicle_slots.h"
#include "quad/plant/plant_model.h"
#include "quad/roles/latency_histogram.h"
#include "quad/roles/loop_keeping.h"
#include "quad/roles/record_flow.h"
#include "quad/roles/samples.h"

namespace quad::roles {

class PlantService {
 public:
  using StallQuery = std::function<bool(std::int64_t from_ns, std::int64_t to_ns)>;
  struct Outputs {
    // Both samples of one vehicle's step; the measurement first (the loop's), truth after.
    std::function<void(const MeasurementSample&, const TruthSample&)> publish;
    std::function<void(const PlantStatusSample&)> status;
    EventSink event;
    // Real time: whether the machine stalled between two wall-clock times [ns] (the process's
    // stall watch); a loop latency whose way it stalled is kept apart, and its command left
    // out of the loop keeping's lateness (loop_keeping.h). None: never.
    StallQuery machine_stalled;
    // Real time: the delay [s] faults put on purpose on the way of a vehicle's commands (its
    // measurement to the attitude controller, its command to the plant), which its lateness
    // does not count (loop_keeping.h). None: 0.
    std::function<double(unsigned vehicle)> injected_delay;
  };
  // `record_window`: steps a vehicle may run ahead of the slowest recorder (lock-step).
  PlantService(const RoleSetup& setup, long record_window, Outputs out);

  // Publishes every vehicle's current step (step 0 at the start; its repeats while the real-time
  // loop closes). `wall_ns`: the send time, for the loop latency.
  void publish_all(std::int64_t wall_ns);
  // A command. Lock-step: it must be of the vehicle's current step.
  void on_actuator(const ActuatorSample& a, std::int64_t steady_ns, std::int64_t wall_ns);
  // A recorder `monitor` has recorded `vehicle` up to `step`, heard at `flow_s` (seconds on a
  // steady clock).
  void on_progress(const std::string& monitor, unsigned vehicle, long step, double flow_s);

  // Lock-step: advances every vehicle that may; true once every vehicle is done.
  // `monitors`: recorders reading the truth feed now.
  bool step(int monitors, double flow_s, std::int64_t wall_ns);

  // Real time: every vehicle has its command of step 0 (the clock may start).
  bool loop_closed() const;
  // Real time: the clock started at `wall_ns`: step k is due at wall_ns + k control_dt (so that
  // a command whose step came due in a machine stall is known as one, loop_keeping.h).
  void start_clock(std::int64_t wall_ns) { clock_start_ns_ = wall_ns; }
  // Real time: one physics step of physics_dt for every commanded vehicle, at `steady_ns`.
  void physics_tick(std::int64_t steady_ns);
  // Real time: the control period of step k is over: every vehicle is at step k, published.
  void publish_step(long k, std::int64_t wall_ns);
  // Real time: "" while the loop keeps up; once it fell behind, why ("could not keep real
  // time from step 51 ..."), and the step it did at.
  const std::string& behind() const { return behind_; }
  long behind_step() const { return behind_step_; }
  const LoopKeeping& keeping() const { return keeping_; }

  // The digest of every vehicle's digest, in id order.
  std::uint64_t digest() const;
  long steps() const;        // steps integrated by the slowest vehicle
  long total_steps() const;  // steps integrated, all vehicles (lock-step: moves while any does)
  long rejected_commands() const { return rejected_; }
  long crashed_vehicles() const { return crashed_; }
  long failsafe_entries() const;
  long deferred() const { return deferred_; }  // times a vehicle waited for the recorder
  long recorders_dropped() const { return flow_.drops(); }  // silent ones no longer waited for
  // Loop latencies [us]: measurement sent -> its command in.
  const LatencyHistogram& latencies_us() const { return latency_us_; }
  // ... of the samples on whose way (send to command in) the machine did not stall: what the
  // loop itself costs, without the hypervisor's pauses (Outputs::machine_stalled).
  const LatencyHistogram& latencies_outside_stalls_us() const { return latency_calm_us_; }
  const RigidBodyState& state(unsigned id) const { return vehicles_.at(id).x; }
  long step_of(unsigned id) const { return vehicles_.at(id).k; }
  FailsafePhase failsafe(unsigned id) const { return vehicles_.at(id).failsafe; }
  // Per vehicle, for the status file: its step, failsafe entries, descents and exits, the
  // command's age and the vehicle's tilt when it first entered it (-1: never), its phase now,
  // crashed, done, and its state now.
  struct VehicleStatus {
    unsigned id;
    long step;
    long failsafe_entries, failsafe_descents, failsafe_exits;
    double first_failsafe_age_s;
    double first_failsafe_tilt_deg;  // angle of b3 from z0 [deg]
    FailsafePhase failsafe;
    bool crashed, done;
    bool rotors;           // flown with rotors (quad/plant/rotors.h)
    long saturated_steps;  // integrations whose command did not fit the rotor bounds
    RigidBodyState state;  // now
  };
  std::vector<VehicleStatus> vehicle_status() const;
  // Lock-step: what the vehicles not yet done wait for ("vehicle 3 waits for its actuator
  // command of step 120; vehicle 5 for the recorders (step 80 ...)"), for a stall's message.
  std::string waiting_for() const;
  // The crashed vehicles, each with the step and the reason ("vehicle 0 at step 0: a state
  // that is not finite"), in id order.
  std::vector<std::string> crashes() const;

 private:
  struct Vehicle {
    // `dt`: the integration step (lock-step: control_dt; real time: physics_dt).
    // `dt`: the integration step; `control_dt`: the sensors' step.
    Vehicle(const VehicleConfig& c, double dt, double control_dt)
        : model(c.plant, c.rotors), x(c.initial) {
      if (has_surroundings(c)) {
        environment.emplace(c.environment, dt, c.id);
        env = environment->next();
      }
      if (!c.sensors.ideal()) sensors.emplace(c.sensors, control_dt, c.id);
      read();
    }
    // The sensors' reading of step k from x (once per step: the sensors draw their noise).
    void read() { reading = sensors ? sensors->sample(x) : ideal_reading(x); }
    PlantModel model;  // the body alone, or with rotors (quad/plant/plant_model.h)
    RigidBodyState x;
    Vec4 rotor_speeds = Vec4::Zero();
    bool rotors_started = false;
    std::optional<EnvironmentModel> environment;  // wind, drag or disturbances
    Environment env;                              // the surroundings of the next integration
    std::optional<SensorModel> sensors;           // none: ideal (the reading is the state)
    SensorReading reading;                        // of step k: what the measurement carries
    Wrench applied;                               // acting on the body now (PlantTruth)
    long saturated_steps = 0;  // integrations whose command did not fit the rotor bounds
    long k = 0;                // step of x
    bool commanded = false;    // a command for step k arrived (lock-step) / ever (real time)
    RigidBodyInput u;          // held command
    long u_step = -1;
    bool done = false;
    std::array<std::int64_t, 64> sent_ns{};  // send time of the measurement of step k, at k % 64
    std::uint64_t digest = 1469598103934665603ULL;  // FNV-1a over the states published
    std::int64_t last_command_ns = 0;  // real time: steady arrival of the latest command
    bool catching_up = false;  // real time: after a silence, until a command is on time again
    FailsafePhase failsafe = FailsafePhase::Off;
    std::int64_t failsafe_since_ns = 0;
    long failsafe_entries = 0;
    long failsafe_descents = 0;
    long failsafe_exits = 0;
    double first_failsafe_age_s = -1.0;
    double first_failsafe_tilt_deg = -1.0;
    bool crashed = false;
    std::string crash;  // "at step K: why"
  };
  void publish(unsigned id, Vehicle& v, std::int64_t wall_ns);
  void integrate(unsigned id, Vehicle& v, const RigidBodyInput& u, double dt);
  void say(Event::Level level, const std::string& text) const;

  RoleSetup setup_;
  Outputs out_;
  RecordFlow flow_;
  VehicleSlots<Vehicle> vehicles_;  // by id (quad/common/vehicle_slots.h)
  std::size_t done_ = 0;
  long rejected_ = 0;
  long crashed_ = 0;
  long deferred_ = 0;
  LatencyHistogram latency_us_, latency_calm_us_;
  LoopKeeping keeping_;
  long ticks_ = 0;  // real time: physics ticks done (the plant's simulated clock)
  std::optional<std::int64_t> clock_start_ns_;  // real time: the wall time step 0 was due at
  std::string behind_;
  long behind_step_ = -1, behind_tick_ = 0;
};

// Real time: the physics ticks of the plant's clock, period `period_ns` from `start_ns`, and
// how late each was taken up (a tick taken more than a period late is an overrun).
class TickClock {
 public:
  TickClock(std::int64_t start_ns, std::int64_t period_ns) : next_(start_ns), period_(period_ns) {}
  // The time of the next tick (call once per tick).
  std::int64_t advance() { return next_ += period_; }
  std::int64_t next() const { return next_; }
  // The tick is taken up at `now_ns` (>= next()).
  void taken(std::int64_t now_ns) {
    const std::int64_t late = now_ns - next_;
    if (late > period_) ++overruns_;
    if (late > worst_) worst_ = late;
  }
  long overruns() const { return overruns_; }
  std::int64_t worst_ns() const { return worst_; }

 private:
  std::int64_t next_, period_;
  long overruns_ = 0;
  std::int64_t worst_ = 0;
};

// Substeps of physics_dt in a control period.
long physics_substeps(const RoleSetup& s);

}  // namespace quad::roles
