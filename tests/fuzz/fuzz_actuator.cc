// actuator -> the plant (one physics step from hover) and the observer's update, as
// quad_plant and quad_observer use it.
#include "QuadPubSubTypes.h"
#include "fuzz_message.h"
#include "quad/dds/codec.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/plant/rigid_body.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quad;
  fuzz::each_admitted<quad_msgs::Actuator>(data, size, [](const quad_msgs::Actuator& m) {
    double thrust = 0.0;
    const AttitudeOutput a = dds::from_actuator(m, &thrust);
    const RigidBody body{RigidBodyParams{}};
    const RigidBodyState x = body.step(RigidBodyState{}, RigidBodyInput{thrust, a.tau_B}, 0.001);
    fuzz::require_finite(x.p_W, "the plant's position");
    fuzz::require_finite(x.w_B, "the plant's rate");
    fuzz::require_finite(x.Q_WB.eps, "the plant's attitude");
    Observer obs(ObserverParams{}, ObserverState{Vec3::Zero(), Vec3::Zero()});
    obs.update(Vec3::Zero(), Mat3::Identity(), thrust, 0.002);
    fuzz::require_finite(obs.output(Vec3::Zero(), Mat3::Identity()).v_hat_W,
                         "the observer's state");
  });
  return 0;
}
