// quad_reference: the single-process reference run. Composes the same libraries the services
// wrap, in the order of quad/loop/vehicle_loop.h, for every vehicle of a scenario, and records one
// CSV per vehicle, run.mcap (every topic of every vehicle, at simulation time) and summary.json
// in the output folder.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "quad/cli/cli.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/mcap_recording.h"
#include "quad/monitor/recording.h"
#include "quad/process/process_log.h"
#include "quad/scenario/scenario_loader.h"

using quad::code;
using quad::Exit;

namespace fs = std::filesystem;

// Exit statuses: 0 every vehicle converged; 1 a vehicle diverged (a state that is not finite) or
// a file could not be written; 2 a bad scenario or option; 4 flown to the end, but a vehicle
// ended farther from its reference than the scenario's converge_within (as quad_launch).

int main(int argc, char** argv) {
  CLI::App app{
      "Single-process reference run of a scenario (the numbers the distributed run must "
      "reproduce).\nWrites <out>/vehicle_<id>.csv, <out>/run.mcap and <out>/summary.json. Exit 0: "
      "every vehicle "
      "converged; 1: one diverged or a file failed; 2: bad input; 4: a vehicle ended farther "
      "than the scenario's converge_within from its reference."};
  quad::cli::add_version(app);
  fs::path scenario_path, out_dir;
  long decimate = 1;
  std::string log_level = "info", compression = "zstd";
  bool no_csv = false, no_mcap = false;
  app.add_option("-s,--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("-o,--out", out_dir, "output folder (created if missing)")->required();
  app.add_option("-d,--decimate", decimate,
                 "keep every N-th step in the CSV and the MCAP (default 1: all)")
      ->check(CLI::Range(1L, 1000000L));
  app.add_flag("--no-csv", no_csv, "write no vehicle_<id>.csv (quad_figures needs them)");
  app.add_flag("--no-mcap", no_mcap, "write no run.mcap");
  app.add_option("--mcap-compression", compression, "run.mcap's chunks: zstd (default), lz4, none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  quad::cli::add_log_level_option(app, log_level);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  quad::dds::setup_process_log("reference");  // the project's log format; NO_COLOR
  spdlog::set_level(spdlog::level::from_str(log_level));

  quad::Scenario scenario;
  try {
    scenario = quad::load_scenario(scenario_path);
  } catch (const quad::ScenarioError& e) {
    spdlog::error("{}", e.what());
    return code(Exit::BadInput);
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    spdlog::error("{}: cannot create output folder: {}", out_dir.string(), ec.message());
    return code(Exit::BadInput);
  }

  try {
    std::vector<quad::VehicleLoop> loops;
    std::vector<std::unique_ptr<quad::CsvWriter>> csv;
    std::vector<quad::RunAccumulator> stats(scenario.vehicles.size());
    for (const auto& v : scenario.vehicles) {
      loops.emplace_back(v, scenario.dt);
      if (!no_csv)
        csv.push_back(std::make_unique<quad::CsvWriter>(
            out_dir / ("vehicle_" + std::to_string(v.id) + ".csv"), decimate));
    }
    std::optional<quad::dds::McapRecording> mcap;
    if (!no_mcap)
      mcap.emplace(out_dir / "run.mcap",
                   quad::mcap::WriterOptions{quad::mcap::compression_of(compression), 1024 * 1024,
                                             "", quad::cli::version()},
                   quad::mcap::Metadata{{"scenario", scenario.name},
                                        {"mode", "reference"},
                                        {"dt", fmt::format("{}", scenario.dt)},
                                        {"log_time", "simulation time"}});
    const long steps = scenario.steps();
    spdlog::info("scenario '{}': {} vehicle(s), dt {} s, {} s ({} steps)", scenario.name,
                 loops.size(), scenario.dt, scenario.duration, steps);
    const auto start = std::chrono::steady_clock::now();
    long next_report = steps / 10;
    for (long k = 0; k <= steps; ++k) {
      for (std::size_t i = 0; i < loops.size(); ++i) {
        const quad::VehicleSample s = loops[i].step();
        if (!s.truth.p_W.allFinite() || !s.setpoint.Q_d.eps.allFinite() ||
            !s.actuator.tau_B.allFinite()) {
          spdlog::error("vehicle {} diverged (non-finite state) at t = {} s",
                        scenario.vehicles[i].id, s.t);
          return code(Exit::Failed);
        }
        stats[i].add(s);
        if (!no_csv) csv[i]->write(s);
        if (mcap && k % decimate == 0) mcap->write_step(scenario.vehicles[i].id, s);
      }
      if (k == next_report && k < steps) {
        spdlog::info("t = {:.1f} s ({:.0f} %)", static_cast<double>(k) * scenario.dt,
                     100.0 * static_cast<double>(k) / static_cast<double>(steps));
        next_report += steps / 10;
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<quad::VehicleSummary> summaries;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      if (!no_csv) csv[i]->close();
      summaries.push_back({scenario.vehicles[i].id, stats[i].summary(), 0, steps, 0, true,
                           loops[i].saturated_steps()});
      const auto& r = summaries.back().run;
      spdlog::info(
          "vehicle {}: final |dp| {:.2e} m, |p~| {:.2e} m, |d_eps| {:.2e}; peak T {:.1f} N",
          summaries.back().id, r.err_p.final, r.err_p_obs.final, r.dq_eps.final, r.thrust.max);
    }
    if (mcap) mcap->close();
    quad::write_summary(
        out_dir / "summary.json",
        {scenario.name, "reference", scenario.dt, steps, wall, scenario.converge_within},
        summaries);
    spdlog::info("done in {:.3f} s wall; wrote {}", wall, out_dir.string());
    // The verdict of quad_launch (docs/operations.md, "Exit status"): a flight that ended
    // farther from its reference than converge_within did not succeed.
    std::string unsettled;
    for (const auto& v : summaries)
      if (!(v.run.err_p.final <= scenario.converge_within))
        unsettled += (unsettled.empty() ? "" : ", ") + std::to_string(v.id);
    if (!unsettled.empty()) {
      spdlog::error("vehicle(s) {} ended farther than converge_within = {} m from the reference",
                    unsettled, scenario.converge_within);
      return code(Exit::NotConverged);
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return code(Exit::Failed);
  }
  return code(Exit::Ok);
}
