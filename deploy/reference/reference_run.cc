#include "reference_run.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "quad/cli/cli.h"
#include "quad/cli/config_error.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/mcap_recording.h"
#include "quad/monitor/recording.h"
#include "quad/monitor/run_folder.h"
#include "quad/scenario/scenario_loader.h"

namespace quad {

namespace fs = std::filesystem;

void add_reference_options(CLI::App& app, ReferenceOptions& o) {
  app.add_option("-s,--scenario", o.scenario, "scenario YAML file")->required();
  app.add_option("-o,--out", o.out_dir, "output folder (created if missing)")->required();
  app.add_option("-d,--decimate", o.decimate,
                 "keep every N-th step in the CSV and the MCAP (default 1: all)")
      ->check(CLI::Range(1L, 1000000L));
  app.add_flag("--no-csv", o.no_csv, "write no vehicle_<id>.csv (quad_figures needs them)");
  app.add_flag("--no-mcap", o.no_mcap, "write no run.mcap");
  app.add_flag("--force", o.force,
               "replace an earlier run's files in the output folder (never a folder that holds "
               "no run)");
  app.add_option("--mcap-compression", o.compression,
                 "run.mcap's chunks: zstd (default), lz4, none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  cli::add_log_level_option(app, o.log_level);
}

namespace {

// The fleet of one scenario flying, with what it records.
class ReferenceRun {
 public:
  ReferenceRun(const Scenario& s, const ReferenceOptions& o)
      : s_(s), o_(o), stats_(s.vehicles.size()) {
    for (const auto& v : s.vehicles) {
      loops_.emplace_back(v, s.dt);
      if (!o.no_csv)
        csv_.push_back(std::make_unique<CsvWriter>(
            o.out_dir / ("vehicle_" + std::to_string(v.id) + ".csv"), o.decimate));
    }
    if (!o.no_mcap)
      mcap_.emplace(
          o.out_dir / "run.mcap",
          mcap::WriterOptions{mcap::compression_of(o.compression), 1024 * 1024, "", cli::version()},
          mcap::Metadata{{"scenario", s.name},
                         {"mode", "reference"},
                         {"dt", fmt::format("{}", s.dt)},
                         {"log_time", "simulation time"}});
  }

  // Steps 0..steps of every vehicle; false (logged) when one diverged.
  bool fly(long steps) {
    long next_report = steps / 10;
    for (long k = 0; k <= steps; ++k) {
      for (std::size_t i = 0; i < loops_.size(); ++i) {
        const VehicleSample smp = loops_[i].step();
        if (!smp.truth.p_W.allFinite() || !smp.setpoint.Q_d.eps.allFinite() ||
            !smp.actuator.tau_B.allFinite()) {
          spdlog::error("vehicle {} diverged (non-finite state) at t = {} s", s_.vehicles[i].id,
                        smp.t);
          return false;
        }
        stats_[i].add(smp);
        if (!o_.no_csv) csv_[i]->write(smp);
        if (mcap_ && k % o_.decimate == 0) mcap_->write_step(s_.vehicles[i].id, smp);
      }
      if (k == next_report && k < steps) {
        spdlog::info("t = {:.1f} s ({:.0f} %)", static_cast<double>(k) * s_.dt,
                     100.0 * static_cast<double>(k) / static_cast<double>(steps));
        next_report += steps / 10;
      }
    }
    return true;
  }

  // Closes the files and writes summary.json; the vehicles' summaries.
  std::vector<VehicleSummary> finish(long steps, double wall) {
    std::vector<VehicleSummary> summaries;
    for (std::size_t i = 0; i < loops_.size(); ++i) {
      if (!o_.no_csv) csv_[i]->close();
      summaries.push_back(
          {s_.vehicles[i].id, stats_[i].summary(), 0, steps, 0, true, loops_[i].saturated_steps()});
      const auto& r = summaries.back().run;
      spdlog::info(
          "vehicle {}: final |dp| {:.2e} m, |p~| {:.2e} m, |d_eps| {:.2e}; peak T {:.1f} N",
          summaries.back().id, r.err_p.final, r.err_p_obs.final, r.dq_eps.final, r.thrust.max);
    }
    if (mcap_) mcap_->close();
    write_summary(o_.out_dir / "summary.json",
                  {s_.name, "reference", s_.dt, steps, wall, s_.converge_within}, summaries);
    return summaries;
  }

 private:
  const Scenario& s_;
  const ReferenceOptions& o_;
  std::vector<VehicleLoop> loops_;
  std::vector<std::unique_ptr<CsvWriter>> csv_;
  std::vector<RunAccumulator> stats_;
  std::optional<dds::McapRecording> mcap_;
};

}  // namespace

Exit run_reference(const ReferenceOptions& o) {
  Scenario scenario;
  try {
    scenario = load_scenario(o.scenario);
  } catch (const ScenarioError& e) {
    spdlog::error("{}", e.what());
    return Exit::BadInput;
  }
  std::optional<RunFolder> folder;  // held to the end: no other run writes into it meanwhile
  try {
    folder.emplace(o.out_dir, "reference-" + fresh_run_id(), o.force);
  } catch (const ConfigError& e) {
    spdlog::error("{}", e.what());
    return Exit::BadInput;
  }
  if (folder->cleared() > 0)
    spdlog::info("--force: cleared {} entries of {}", folder->cleared(), o.out_dir.string());
  try {
    ReferenceRun run(scenario, o);
    const long steps = scenario.steps();
    spdlog::info("scenario '{}': {} vehicle(s), dt {} s, {} s ({} steps)", scenario.name,
                 scenario.vehicles.size(), scenario.dt, scenario.duration, steps);
    const auto start = std::chrono::steady_clock::now();
    if (!run.fly(steps)) return Exit::Failed;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::vector<VehicleSummary> summaries = run.finish(steps, wall);
    spdlog::info("done in {:.3f} s wall; wrote {}", wall, o.out_dir.string());
    // quad_launch's verdict (docs/operations.md, "Exit status"): a flight that ended farther
    // from its reference than converge_within did not succeed.
    std::string unsettled;
    for (const auto& v : summaries)
      if (!(v.run.err_p.final <= scenario.converge_within))
        unsettled += (unsettled.empty() ? "" : ", ") + std::to_string(v.id);
    if (!unsettled.empty()) {
      spdlog::error("vehicle(s) {} ended farther than converge_within = {} m from the reference",
                    unsettled, scenario.converge_within);
      return Exit::NotConverged;
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return Exit::Failed;
  }
  return Exit::Ok;
}

}  // namespace quad
