#include "plant_loop.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "quad/runtime/main_loop.h"

namespace quad::dds {
namespace {

std::string fixed_s(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

std::chrono::microseconds micros(double s) {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::duration<double>(s));
}

}  // namespace

RealtimeRun run_realtime(Node& node, roles::PlantService& plant, const ServiceSetup& S,
                         const std::function<void()>& take_commands) {
  // Close the loop before the clock starts: step 0 goes out every control period until every
  // vehicle's command for it is in (a reader that matched late gets a repeat), so no
  // controller runs against a plant that is not yet listening.
  const long long t_close = steady_ns();
  while (true) {
    take_commands();
    if (plant.loop_closed() || stop_requested()) break;
    if (steady_ns() - t_close > static_cast<long long>(S.match_timeout * 1e9))
      throw StartupIncomplete("start-up: no actuator command for step 0 after " +
                              std::to_string(S.match_timeout) + " s");
    plant.publish_all(node.clock().now_ns());
    node.flush_sets();
    node.wakeup().wait_for(micros(S.control_dt));
  }
  spdlog::info("loop closed after {:.3f} s; clock started",
               1e-9 * static_cast<double>(steady_ns() - t_close));
  const roles::RoleSetup R = role_setup(S);
  node.start_link_reports();  // not in the first physics step
  roles::TickClock ticks(steady_ns(), static_cast<long long>(R.realtime.physics_dt * 1e9));
  const long long start_wall_ns = node.clock().now_ns();
  plant.start_clock(start_wall_ns);
  node.set_running(true);
  const long level_steps = std::lround(R.realtime.failsafe.level_s / R.control_dt);
  for (long k = 1; k <= S.last_step && !stop_requested(); ++k) {
    for (long i = 0; i < roles::physics_substeps(R); ++i) {
      ticks.advance();
      // Wait for the tick, taking commands the moment they arrive (their latency is measured
      // on arrival); they act from this tick on (zero-order hold).
      while (true) {
        take_commands();
        const long long now = steady_ns();
        if (now >= ticks.next()) {
          ticks.taken(now);
          break;
        }
        node.wakeup().wait_for(std::chrono::microseconds((ticks.next() - now) / 1000));
      }
      plant.physics_tick(steady_ns());
    }
    plant.publish_step(k, node.clock().now_ns());
    node.flush_sets();
    node.report_links();
    if (!plant.behind().empty() && k >= plant.behind_step() + level_steps) break;
    if (plant.crashed_vehicles() == static_cast<long>(S.vehicles.size())) break;  // none flies
  }
  const RealtimeRun r{!stop_requested() && plant.behind().empty(), ticks.overruns(),
                      1e-6 * static_cast<double>(ticks.worst_ns()), plant.behind(), start_wall_ns};
  if (r.late_ticks > 0)
    spdlog::warn("{} physics step(s) started more than a step late (the latest by {:.1f} ms)",
                 r.late_ticks, r.latest_ms);
  return r;
}

bool run_lockstep(Node& node, roles::PlantService& plant, const ServiceSetup& S, long long t_run_ns,
                  const std::function<void(double flow_s)>& take_inputs,
                  const std::function<int()>& monitors, std::string& stall) {
  node.set_running(true);
  plant.publish_all(node.clock().now_ns());
  node.flush_sets();  // step 0 of every vehicle, in one sample per topic (sample_set.h)
  // A stall: no vehicle stepped for the scenario's stall_timeout.
  long last_steps = -1;
  long long last_progress = steady_ns();
  return run_until_done(node, [&] {
    const double flow_s = 1e-9 * static_cast<double>(steady_ns() - t_run_ns);
    take_inputs(flow_s);
    const bool done = plant.step(monitors(), flow_s, node.clock().now_ns());
    const long steps = plant.total_steps();
    const long long now = steady_ns();
    if (steps != last_steps) {
      last_steps = steps;
      last_progress = now;
    } else if (!done &&
               now - last_progress > static_cast<long long>(S.scenario.stall_timeout * 1e9)) {
      stall = "the loop stalled: no step for " + fixed_s(S.scenario.stall_timeout) +
              " s (stall_timeout): " + plant.waiting_for();
      return true;
    }
    return done;
  });
}

}  // namespace quad::dds
