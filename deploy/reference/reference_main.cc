// quad_reference: the single-process reference run (reference_run.h).
#include <spdlog/spdlog.h>

#include "quad/cli/cli.h"
#include "quad/process/process_log.h"
#include "reference_run.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Single-process reference run of a scenario (the numbers the distributed run must "
      "reproduce).\nWrites <out>/vehicle_<id>.csv, <out>/run.mcap and <out>/summary.json. Exit 0: "
      "every vehicle converged; 1: one diverged or a file failed; 2: bad input; 4: a vehicle "
      "ended farther than the scenario's converge_within from its reference."};
  quad::cli::add_version(app);
  quad::ReferenceOptions o;
  quad::add_reference_options(app, o);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  quad::dds::setup_process_log("reference");  // the project's log format; NO_COLOR
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  return quad::code(quad::run_reference(o));
}
