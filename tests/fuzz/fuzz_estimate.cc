// estimate -> the position controller (thrust, desired attitude and rates), as quad_position
// uses it, against the paper's trajectory.
#include "QuadPubSubTypes.h"
#include "fuzz_message.h"
#include "quad/dds/codec.h"
#include "quad/loop/vehicle_loop.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quad;
  fuzz::each_admitted<quad_msgs::Estimate>(data, size, [](const quad_msgs::Estimate& m) {
    PositionController pos{PositionParams{}};
    const PositionOutput o =
        pos.update(PositionInput{dds::from_estimate(m), evaluate(paper_trajectory(), 2.0)}, 0.002);
    fuzz::require_finite(o.thrust, "the thrust");
    fuzz::require_finite(o.Q_d.eps, "the desired attitude");
    fuzz::require_finite(o.w_d_B, "the desired rate");
    fuzz::require_finite(o.w_d_dot_B, "the desired rate's derivative");
  });
  return 0;
}
