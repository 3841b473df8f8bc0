#include "plant_report.h"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "quad/runtime/status.h"

namespace quad::dds {
namespace {

// p50, p99 and max of the loop latencies [us], as a log line.
std::string latency_report(const roles::LatencyHistogram& h) {
  if (h.count() == 0) return "no samples";
  char buf[160];
  std::snprintf(buf, sizeof buf, "p50 %.0f us, p99 %.0f us, max %.0f us over %ld", h.quantile(0.5),
                h.quantile(0.99), h.max(), h.count());
  return buf;
}

// A vehicle's state for the status file: position, velocity, tilt and body rate.
nlohmann::json final_state(const RigidBodyState& x) {
  const auto v3 = [](const Vec3& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  return {{"position_m", v3(x.p_W)},
          {"velocity_m_s", v3(x.v_W)},
          {"tilt_deg", tilt_deg(x.Q_WB)},
          {"rate_rad_s", x.w_B.norm()}};
}

}  // namespace

void report(const roles::PlantService& plant, const Node& node, const ServiceOptions& opt,
            bool finished, bool lockstep, double wall, const std::string& status,
            const RealtimeRun& rt, const std::string& stall) {
  if (plant.deferred() > 0)
    spdlog::info("vehicles waited {} time(s) for the recorder", plant.deferred());
  spdlog::info(
      "state digest {:016x} (FNV-1a of every state published); rejected_commands={} "
      "failsafe_entries={} crashed_vehicles={}",
      plant.digest(), plant.rejected_commands(), plant.failsafe_entries(),
      plant.crashed_vehicles());
  spdlog::info("{} {} steps in {:.3f} s ({:.0f} steps/s); loop latency {}; status: {}",
               finished ? "finished" : "stopped", plant.steps(), wall,
               static_cast<double>(plant.steps()) / wall, latency_report(plant.latencies_us()),
               status);
  if (!lockstep)
    spdlog::info("loop latency outside the machine's stalls: {}",
                 latency_report(plant.latencies_outside_stalls_us()));
  nlohmann::json st = status_of(node, "plant", opt.name_or("plant"), finished);
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(plant.digest()));
  st["digest"] = digest;
  st["steps"] = plant.steps();
  st["wall_s"] = wall;
  st["steps_per_s"] = static_cast<double>(plant.steps()) / wall;
  st["loop_latency"] = percentiles(plant.latencies_us());
  if (!lockstep)
    st["loop_latency_outside_stalls"] = percentiles(plant.latencies_outside_stalls_us());
  st["rejected_commands"] = plant.rejected_commands();
  st["failsafe_entries"] = plant.failsafe_entries();
  st["crashed_vehicles"] = plant.crashed_vehicles();
  st["crashes"] = plant.crashes();
  st["stall"] = stall.empty() ? nlohmann::json() : nlohmann::json(stall);
  st["behind"] = rt.behind.empty() ? nlohmann::json() : nlohmann::json(rt.behind);
  if (!lockstep) {
    const roles::LoopKeeping& k = plant.keeping();
    st["loop_keeping"] = {
        {"bound_s", k.params().bound_s},
        {"window_s", static_cast<double>(k.params().window_periods) * k.params().control_dt},
        {"worst_late_share", k.worst_late_share()},
        {"commands_in_stalls", k.commands_in_stalls()}};
  }
  st["recorder_waits"] = plant.deferred();
  st["recorders_dropped"] = plant.recorders_dropped();
  if (!lockstep) {
    st["physics_ticks"] = {{"late", rt.late_ticks}, {"latest_ms", rt.latest_ms}};
    st["clock_start_wall_ns"] = rt.start_wall_ns;  // step k is due at this + k control_dt
  }
  for (const auto& v : plant.vehicle_status())
    st["vehicles"].push_back({{"id", v.id},
                              {"step", v.step},
                              {"failsafe_entries", v.failsafe_entries},
                              {"failsafe_descents", v.failsafe_descents},
                              {"failsafe_exits", v.failsafe_exits},
                              {"first_failsafe_age_s", v.first_failsafe_age_s},
                              {"failsafe", to_string(v.failsafe)},
                              {"crashed", v.crashed},
                              {"done", v.done},
                              {"first_failsafe_tilt_deg", v.first_failsafe_tilt_deg},
                              {"rotors", v.rotors},
                              {"saturated_steps", v.saturated_steps},
                              {"final", final_state(v.state)}});
  write_status(opt.status, st);
}

}  // namespace quad::dds
