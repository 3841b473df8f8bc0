// measurement -> the observer process's velocity source (each one, with a position every step
// and every 5 steps, its estimate and update) and the attitude controller (its torque and
// inertia estimate), as their processes use it.
#include "QuadPubSubTypes.h"
#include "fuzz_message.h"
#include "quad/dds/codec.h"
#include "quad/loop/vehicle_loop.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quad;
  fuzz::each_admitted<quad_msgs::Measurement>(data, size, [](const quad_msgs::Measurement& m) {
    const RigidBodyState x = dds::from_measurement(m);
    const EstimatorInput in = estimator_input(SensorReading{x, m.fresh()});
    for (const auto& [source, period] :
         {std::pair{VelocitySource::Observer, 1L}, std::pair{VelocitySource::Observer, 5L},
          std::pair{VelocitySource::FiniteDifference, 1L},
          std::pair{VelocitySource::Measured, 1L}}) {
      VelocityEstimator e({source, 10.0}, ObserverParams{}, ObserverState{}, period);
      const ObserverOutput o = e.output(in);
      fuzz::require_finite(o.p_hat_dot_W, "the estimate");
      fuzz::require_finite(o.v_hat_dot_free_W, "the estimate");
      e.update(in, 9.8, 0.002);
      fuzz::require_finite(e.output(in).v_hat_W, "the velocity source's state");
    }
    fuzz::run_attitude_controller(AttitudeInput{x.Q_WB, x.w_B, Quat{}, Vec3::Zero(), Vec3::Zero()});
  });
  return 0;
}
