// mission -> the trajectory quad_position flies (valid_mission: a known kind, valid numbers),
// sampled over its first minute.
#include "QuadPubSubTypes.h"
#include "fuzz_message.h"
#include "quad/dds/codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quad;
  quad_msgs::Mission m;
  if (!fuzz::decode<quad_msgs::MissionPubSubType>(data, size, m)) return 0;
  const std::optional<TrajectorySpec> spec = dds::valid_mission(m);
  if (!spec) return 0;
  for (double t = 0.0; t < 60.0; t += 1.7) {
    const TrajectorySample s = evaluate(*spec, t);
    fuzz::require_finite(s.p_W, "the reference position");
    fuzz::require_finite(s.j_W, "the reference jerk");
  }
  return 0;
}
