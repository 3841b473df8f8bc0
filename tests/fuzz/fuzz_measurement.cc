// measurement -> the observer (its estimate and update) and the attitude controller (its
// torque and inertia estimate), as their processes use it.
#include "QuadPubSubTypes.h"
#include "fuzz_message.h"
#include "quad/dds/codec.h"
#include "quad/loop/vehicle_loop.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quad;
  fuzz::each_admitted<quad_msgs::Measurement>(data, size, [](const quad_msgs::Measurement& m) {
    const RigidBodyState x = dds::from_measurement(m);
    Observer obs(ObserverParams{}, ObserverState{Vec3::Zero(), Vec3::Zero()});
    const ObserverOutput e = obs.output(x.p_W, rotation(x.Q_WB));
    fuzz::require_finite(e.p_hat_dot_W, "the estimate");
    fuzz::require_finite(e.v_hat_dot_free_W, "the estimate");
    obs.update(x.p_W, rotation(x.Q_WB), 9.8, 0.002);
    fuzz::require_finite(obs.output(x.p_W, rotation(x.Q_WB)).v_hat_W, "the observer's state");
    fuzz::run_attitude_controller(AttitudeInput{x.Q_WB, x.w_B, Quat{}, Vec3::Zero(), Vec3::Zero()});
  });
  return 0;
}
