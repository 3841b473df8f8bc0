// attitude_setpoint -> the attitude controller, as quad_attitude uses it (the vehicle at rest,
// level).
#include "QuadPubSubTypes.h"
#include "fuzz_message.h"
#include "quad/dds/codec.h"
#include "quad/loop/vehicle_loop.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quad;
  fuzz::each_admitted<quad_msgs::AttitudeSetpoint>(
      data, size, [](const quad_msgs::AttitudeSetpoint& m) {
        const PositionOutput sp = dds::from_setpoint(m);
        fuzz::run_attitude_controller(
            AttitudeInput{Quat{}, Vec3::Zero(), sp.Q_d, sp.w_d_B, sp.w_d_dot_B});
      });
  return 0;
}
