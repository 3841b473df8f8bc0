// The single-process reference run: composes the same libraries the services wrap, in the
// order of quad/loop/vehicle_loop.h, for every vehicle of a scenario, and records one CSV per
// vehicle, run.mcap (every topic of every vehicle, at simulation time) and summary.json in the
// output folder. No DDS.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "quad/cli/exit_code.h"

namespace quad {

struct ReferenceOptions {
  std::filesystem::path scenario;
  std::filesystem::path out_dir;
  long decimate = 1;  // every N-th step in the CSV and the MCAP
  std::string log_level = "info";
  std::string compression = "zstd";  // run.mcap's chunks: zstd, lz4, none
  bool no_csv = false;
  bool no_mcap = false;
  bool force = false;  // replace an earlier run's files in out_dir (quad/monitor/run_folder.h)
};
void add_reference_options(CLI::App& app, ReferenceOptions& o);

// Flies the scenario and writes the outputs. Exit: Ok every vehicle converged; Failed a
// vehicle diverged (a state that is not finite) or a file could not be written; BadInput a bad
// scenario or folder (one in use by another run, or not empty without force: it takes the
// folder as quad_launch does, quad/monitor/run_folder.h); NotConverged flown to the end, but a
// vehicle ended farther from its reference than the scenario's converge_within (quad_launch's
// verdict).
Exit run_reference(const ReferenceOptions& o);

}  // namespace quad
