// The fleet as Foxglove's 3D panel draws it: two channels, JSON encoded against the JSON
// Schemas in monitor/scene/schemas/ (the part of Foxglove's published schemas written here):
//   /scene/transforms  foxglove.FrameTransform, world -> vehicle_<id>, one message per vehicle
//                      every frame period of its sample time: translation p_W, rotation q_WB
//                      (the truth's; the transform gives the child's origin and orientation
//                      in the parent, as R(q_WB) maps body vectors to world ones);
//   /scene/entities    foxglove.SceneUpdate, per vehicle the entity "vehicle_<id>" in its own
//                      frame (frame locked: it moves with the transform) and the entity
//                      "vehicle_<id>/reference" in the world frame; sent when a vehicle first
//                      appears and again whenever its state changes.
// The vehicle is drawn in its body frame (x forward, y left, z up; rotors in X configuration
// at (+-a, +-a), a = l / sqrt(2), as quad/plant/rotors.h has them): a hub, two arms along the
// diagonals, four rotor discs (the front two lighter, to show the heading) and its id above
// it, coloured by its state (flying, failsafe, crashed). The reference is the line of p_d(t)
// over the whole run (its trajectory's spec, evaluated).
// Crashed: a number not finite, p farther than `diverged_err_p` from p_d(t) (the fleet
// monitor's divergence bound), or a position frozen while the velocity is 1 mm/s or more (the
// plant holds a crashed vehicle's last plausible state: quad/plant/crash.h; a vehicle crashed
// at rest, v = 0, is not told apart from one hovering).
// Times: the caller's log time (stamp_ns) is every message's timestamp.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "quad/common/quaternion.h"
#include "quad/trajectory/trajectory.h"

namespace quad::monitor {

// The JSON Schema texts of the two channels' messages (compiled in from schemas/).
const std::string& frame_transform_schema();
const std::string& scene_update_schema();
// The JSON Schema of the recorder's /vehicle_<id>/errors (quad.SampleErrors: a plot's data).
const std::string& sample_errors_schema();
inline constexpr const char* kSceneTransforms = "/scene/transforms";
inline constexpr const char* kSceneEntities = "/scene/entities";

// The sample time from which the frame after the one at `t` is due: one `period` after t's
// slot (k period <= t), not after t, so that frames do not drift with the step; a hair early
// against rounding.
double next_frame_slot(double t, double period);

enum class VehicleState { Flying, Failsafe, Crashed };
const char* to_string(VehicleState s);

struct SceneParams {
  double frame_period_s = 1.0 / 30.0;  // sample time between two transforms of a vehicle [s]
  double diverged_err_p = 50.0;        // [m]
  int reference_points = 400;          // points of the reference line, at most
};

// A vehicle as drawn: its arm length l [m] (the rotors'; a vehicle without rotors is drawn
// at 0.2 m) and its reference over [0, duration] s.
struct VehicleLook {
  double arm_length = 0.2;
  TrajectorySpec trajectory;
  double duration = 0.0;
};

class FleetScene {
 public:
  // A message due on one of the two channels.
  struct Message {
    const char* topic;  // kSceneTransforms or kSceneEntities
    std::string json;
    std::string key;  // entities: "vehicle_<id>" (each stands until the vehicle's next); else ""
  };
  using Emit = std::function<void(const Message&)>;

  explicit FleetScene(SceneParams p = {}) : p_(p) {}
  void add_vehicle(unsigned id, const VehicleLook& look);
  // The plant's failsafe for vehicle `id` (plant_status): on or off.
  void set_failsafe(unsigned id, bool on, std::uint64_t stamp_ns, const Emit& emit);
  // Vehicle `id`'s truth at sample time t [s] (position [m], velocity [m/s], attitude):
  // emits its entities when it is new or its state changed, and its transform when a frame
  // period has passed since the last one. A vehicle not added is ignored.
  void truth(unsigned id, double t, std::uint64_t stamp_ns, const Vec3& p_W, const Vec3& v_W,
             const Quat& q_WB, const Emit& emit);
  VehicleState state(unsigned id) const;

 private:
  struct Vehicle {
    VehicleLook look;
    std::vector<Vec3> reference;  // the line's points
    bool failsafe = false, crashed = false, drawn = false;
    VehicleState drawn_as = VehicleState::Flying;
    double next_frame_t = -1e300;
    bool has_p = false;
    Vec3 last_p = Vec3::Zero();
  };
  VehicleState state_of(const Vehicle& v) const;
  void redraw_if_changed(unsigned id, Vehicle& v, std::uint64_t stamp_ns, const Emit& emit);
  SceneParams p_;
  std::map<unsigned, Vehicle> vehicles_;
};

// The JSON texts themselves (exposed for the tests).
std::string frame_transform_json(unsigned id, std::uint64_t stamp_ns, const Vec3& p_W,
                                 const Quat& q_WB);
std::string vehicle_entities_json(unsigned id, std::uint64_t stamp_ns, double arm_length,
                                  VehicleState state, const std::vector<Vec3>& reference);
// A quad.SampleErrors message (the recorder's /vehicle_<id>/errors): errors as metrics.h has
// them [m, m, m/s, 1].
std::string sample_errors_json(unsigned id, long step, double t, double err_p, double err_p_obs,
                               double err_v_obs, double dq_eps);

}  // namespace quad::monitor
