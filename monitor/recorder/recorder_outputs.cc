// The recorder's end: the CSVs closed (or written from run.mcap), summary.json (the reference
// runner's format), the status file (status.h) and the exit code.
#include <spdlog/spdlog.h>

#include <chrono>

#include "quad/monitor/dashboard_json.h"
#include "quad/monitor/mcap_playback.h"
#include "quad/runtime/status.h"
#include "recorder.h"

namespace quad {

using namespace quad::dds;
namespace fs = std::filesystem;

void Recorder::write_csv_from_mcap() {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path file = ro_.out_dir / "run.mcap";
  spdlog::info("writing the {} vehicle CSV(s) from {} (--csv end)", S_.vehicles.size(),
               file.string());
  // Decimated as run.mcap is (McapTimes::records): every step in it goes in.
  for (const auto& v : S_.vehicles)
    csv_[v.id] =
        std::make_unique<CsvWriter>(ro_.out_dir / ("vehicle_" + std::to_string(v.id) + ".csv"), 1);
  try {
    const PlaybackResult r = play_mcap(file, {[&](unsigned id, const VehicleSample& s) {
                                                if (const auto w = csv_.find(id); w != csv_.end())
                                                  w->second->write(s);
                                              },
                                              nullptr, nullptr});
    long steps = 0;
    for (const auto& [id, v] : r.vehicles) steps += v.steps;
    spdlog::info("wrote {} step(s) into the vehicle CSVs in {:.2f} s", steps,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const mcap::ReadError& e) {
    // Our own file, just closed: unreadable means the disk lost it; the CSVs are not whole.
    throw RecordingWriteError(std::string(e.what()) + " (the vehicle CSVs are written from it)");
  }
}

void Recorder::write_outputs(bool finished, double wall) {
  const bool lockstep = S_.mode == Mode::Lockstep;
  std::vector<VehicleSummary> summaries;
  for (const auto& [id, v] : recorder_.vehicles()) {
    if (const auto w = csv_.find(id); w != csv_.end()) w->second->close();
    summaries.push_back({static_cast<int>(id), v.stats.summary(), v.first_written, v.last_written,
                         v.assembler.dropped(), v.done});
    if (v.assembler.skipped_at_start() > 0)
      spdlog::info(
          "vehicle {}: joined late: recording from step {} ({} older step(s) were no "
          "longer in every feed's history)",
          id, v.first_written, v.assembler.skipped_at_start());
    if (!v.done)
      spdlog::warn("vehicle {}: recorded up to step {} of {} ({})", id, v.last_written,
                   S_.last_step, v.assembler.waiting_for());
  }
  write_summary(ro_.out_dir / "summary.json",
                {S_.scenario.name, lockstep ? "lockstep" : "realtime", S_.control_dt, S_.last_step,
                 wall, S_.scenario.converge_within},
                summaries);
  spdlog::info(
      "{}: {} vehicle(s) complete, {} incomplete step(s) dropped, {:.2f} s; wrote {}; "
      "status: {}",
      finished ? "finished" : "stopped", recorder_.vehicles_done(), recorder_.dropped(), wall,
      ro_.out_dir.string(), node_.status_report());
  nlohmann::json st = status_of(node_, "recorder", opt_.name_or("recorder"), finished);
  st["vehicles_complete"] = recorder_.vehicles_done();
  st["dropped_steps"] = recorder_.dropped();
  st["wall_s"] = wall;
  st["event_log_complete"] = !events_.failed();
  st["csv"] = ro_.no_csv    ? "none"
              : csv_at_end_ ? "end"
                            : "live";  // when the vehicle CSVs were written
  st["cpu_s"] = {{"startup", cpu_startup_s_},
                 {"recording", cpu_recording_s_},
                 {"csv_export", cpu_csv_export_s_}};
  st["feeds_renewed"] = feeds_.renewed;
  // run.mcap's samples in the bytes they came in, and those serialized again (batch_cdr.h).
  st["mcap_samples"] = {{"as_received", truth_.cut() + measurement_.cut() + estimate_.cut() +
                                            setpoint_.cut() + actuator_.cut()},
                        {"serialized", truth_.uncut() + measurement_.uncut() + estimate_.uncut() +
                                           setpoint_.uncut() + actuator_.uncut()}};
  // When the first truth came after start-up [s] (null: never), and the warnings that nothing
  // had come yet.
  st["first_truth_s"] =
      silence_.first_truth_s() < 0.0 ? nlohmann::json() : nlohmann::json(silence_.first_truth_s());
  st["silence_warnings"] = silence_.notes();
  if (foxglove_) {
    const auto f = foxglove_->counts();
    st["foxglove"] = {{"port", foxglove_->port()},     {"connections", f.connections},
                      {"clients", f.clients},          {"sent", f.sent},
                      {"dropped", f.dropped},          {"behind", f.behind},
                      {"bad_requests", f.bad_requests}};
  }
  st["fleet"] = fleet_json(live_.snapshot());  // what /api/fleet said last: errors, links, hosts
  for (const auto& [id, v] : recorder_.vehicles())
    st["vehicles"].push_back({{"id", id},
                              {"first_step", v.first_written},
                              {"last_step", v.last_written},
                              {"complete", v.done},
                              {"dropped_steps", v.assembler.dropped()},
                              {"skipped_at_start", v.assembler.skipped_at_start()}});
  write_status(opt_.status, st);
}

Exit Recorder::finish(bool finished) {
  write_outputs(finished, 1e-9 * static_cast<double>(steady_ns() - t_start_));
  if (events_.failed()) {
    spdlog::error("the event log could not be written completely");
    return Exit::Failed;
  }
  if (S_.mode == Mode::Lockstep && !recorder_.done()) {
    spdlog::error("lock-step recording incomplete: {} of {} vehicle(s) recorded to the end",
                  recorder_.vehicles_done(), S_.vehicles.size());
    return Exit::Failed;
  }
  return Exit::Ok;
}

}  // namespace quad
