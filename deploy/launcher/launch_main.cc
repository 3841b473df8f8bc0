// quad_launch: the main job (launch_run.h). Exit (quad/cli/exit_code.h, verdict.h): 0 every
// vehicle flew to the end, recorded whole, converged; 1 a failure (a child failed, a crash, a
// stall, an incomplete recording, a time-out); 2 bad configuration (launch_options.h); 4 not
// converged; 5 the recording has gaps; 130 interrupted.
#include "launch_run.h"
#include "quad/cli/cli.h"
#include "quad/runtime/service.h"

int main(int argc, char** argv) {
  CLI::App app{
      "quad_launch: flies a scenario with one process per role (plant, observer, "
      "position and attitude controllers) and a recorder, over Fast DDS on this "
      "machine; leaves <out>/vehicle_<id>.csv, summary.json, figures/ and logs/."};
  quad::cli::add_version(app);
  quad::launch::LaunchOptions o;
  quad::launch::add_launch_options(app, o);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  if (!o.replay.empty()) return quad::launch::exec_replay(o);
  return quad::dds::run_process("launch", [&] {
    return quad::dds::declare_exit(quad::launch::launch(o, {argv, argv + argc}));
  });
}
