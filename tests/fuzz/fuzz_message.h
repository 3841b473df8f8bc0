// Shared by the message fuzz targets: the bytes are a sample set's CDR payload as it would
// come off the wire (quad/dds/sample_set.h); each target runs what the receiving process does
// with each of its samples (decode, the input guard of quad/inputs/input_guard.h, the conversion,
// the pure code that consumes it) and aborts when an admitted sample makes that code's output or
// state non-finite.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "quad/dds/safe_type.h"
#include "quad/dds/sample_content.h"
#include "quad/dds/sample_set.h"
#include "quad/inputs/input_guard.h"
#include "quad/loop/vehicle_loop.h"

namespace quad::fuzz {

template <typename PubSubType, typename Msg>
bool decode(const std::uint8_t* data, std::size_t size, Msg& m) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  dds::SafeType<PubSubType> type;  // as the processes' readers decode (node.h)
  return type.deserialize(&payload, &m);
}

// A real-time reader (500 Hz: a second of steps either way) of a 4-vehicle scenario whose
// vehicles are all at step 1000.
inline InputGuard realtime_guard() {
  InputGuardParams p;
  p.max_lag_steps = 500;
  p.max_lead_steps = 500;
  p.resync_after = 3;
  InputGuard g(p, {0, 1, 2, 3});
  for (unsigned v = 0; v < 4; ++v) g.accept(v, 1000, SampleContent{});
  return g;
}

template <typename Msg>
bool admitted(const Msg& m) {
  InputGuard g = realtime_guard();
  return g.accept(m.vehicle_id(), m.header().step(), dds::content_of(m));
}

// Decodes a sample set of Msg and calls f on each of its samples the guard admits.
template <typename Msg, typename F>
void each_admitted(const std::uint8_t* data, std::size_t size, F&& f) {
  typename dds::set_of<Msg>::type set;
  if (!decode<typename dds::set_of<Msg>::pubsub>(data, size, set)) return;
  for (const Msg& m : set.items())
    if (admitted(m)) f(m);
}

template <typename Derived>
void require_finite(const Derived& x, const char* what) {
  if (!x.allFinite()) {
    std::fprintf(stderr, "fuzz: an admitted sample made %s non-finite\n", what);
    std::abort();
  }
}
inline void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    std::fprintf(stderr, "fuzz: an admitted sample made %s non-finite\n", what);
    std::abort();
  }
}

// One step of the attitude controller (measurement and setpoint targets): torque and inertia
// estimate must stay finite.
inline void run_attitude_controller(const AttitudeInput& in) {
  AttitudeController att{AttitudeParams{}};
  const AttitudeOutput a = att.update(in, 0.002);
  require_finite(a.tau_B, "the torque");
  require_finite(a.theta_hat, "the inertia estimate");
}

}  // namespace quad::fuzz
