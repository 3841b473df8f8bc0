// The plant process's two clocks, apart from its main: real time closes the loop, then keeps
// the physics clock on the wall (physics_dt ticks, commands taken the moment they arrive and
// held from the next tick on); lock-step steps every vehicle that may until all are done or
// the loop stalls. What the plant decides at each tick or step is PlantService's
// (quad/roles/plant_service.h); these loops only call it at the right times.
#pragma once

#include <functional>
#include <string>

#include "quad/roles/plant_service.h"
#include "quad/runtime/service.h"

namespace quad::dds {

// What a real-time run gives its report: finished or stopped, and its late ticks.
struct RealtimeRun {
  bool finished = false;        // false: stopped
  long late_ticks = 0;          // physics steps started more than a step late
  double latest_ms = 0;         // the latest start of a physics step [ms late]
  std::string behind;           // the loop could not keep real time: why (PlantService::behind())
  long long start_wall_ns = 0;  // the wall clock when the physics clock started (step 0)
};
// Real time: closes the loop (step 0 again every control period until every vehicle's command
// for it is in; StartupIncomplete after the match timeout), then runs the physics clock to the
// last step; a loop that fell behind ends it once the failsafe has flown the vehicles level
// for its `level` time. `take_commands` hands the commands that came to the plant.
RealtimeRun run_realtime(Node& node, roles::PlantService& plant, const ServiceSetup& S,
                         const std::function<void()>& take_commands);

// Lock-step: publishes step 0, then calls `take_inputs(flow_s)` (commands and the recorders'
// progress; flow_s: seconds since `t_run_ns`) and steps, until every vehicle is done (true),
// the process is stopped (false), or no vehicle stepped for the scenario's stall_timeout
// (false, with `stall` saying what each vehicle waits for). `monitors`: the recorders reading
// the truth feed now.
bool run_lockstep(Node& node, roles::PlantService& plant, const ServiceSetup& S, long long t_run_ns,
                  const std::function<void(double flow_s)>& take_inputs,
                  const std::function<int()>& monitors, std::string& stall);

}  // namespace quad::dds
