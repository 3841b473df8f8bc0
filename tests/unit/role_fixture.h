// Shared set-up of the role services' tests: a RoleSetup of the paper's vehicle (the
// scenario defaults), a given number of vehicles, and the services' outputs collected.
#pragma once

#include <vector>

#include "quad/roles/samples.h"

namespace quad::roles::testing {

inline constexpr std::int64_t kMs = 1000000;  // [ns]

// `n` paper vehicles with ids 0 .. n-1; 1 kHz lock-step or 500 Hz real time (deadline 6 ms,
// failsafe after 0.25 s, levelled for 1 s), `last_step` steps.
inline RoleSetup paper_setup(Mode mode, int n = 1, long last_step = 100) {
  RoleSetup s;
  s.mode = mode;
  s.control_dt = mode == Mode::Lockstep ? 0.001 : 0.002;
  s.last_step = last_step;
  s.deadline_s = mode == Mode::Lockstep ? 0.0 : 3 * s.control_dt;
  for (int i = 0; i < n; ++i) {
    VehicleConfig v;
    v.id = i;
    v.initial.p_W = Vec3(2.5, 2.5, 0.0);
    v.trajectory.kind = TrajectoryKind::Hover;
    v.trajectory.centre_W = Vec3(0.0, 0.0, 1.0);
    s.vehicles.push_back(v);
  }
  return s;
}

// The events a service said, at or above `level`.
struct EventLog {
  std::vector<Event> events;
  EventSink sink() {
    return [this](const Event& e) { events.push_back(e); };
  }
  std::size_t count(Event::Level level) const {
    std::size_t n = 0;
    for (const Event& e : events) n += e.level == level;
    return n;
  }
};

}  // namespace quad::roles::testing
