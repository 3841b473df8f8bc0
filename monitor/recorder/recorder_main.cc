// quad_recorder: records a distributed run (recorder.h), with the monitor's live views.
#include <csignal>

#include "quad/cli/cli.h"
#include "recorder.h"

int main(int argc, char** argv) {
  CLI::App app{
      "quad_recorder: records a distributed run (per-vehicle CSV and summary.json, "
      "the reference runner's format; run.mcap; events.jsonl; links.csv)."};
  quad::cli::add_version(app);
  quad::dds::ServiceOptions opt;
  quad::dds::add_service_options(app, opt);
  quad::RecorderOptions ro;
  quad::add_recorder_options(app, ro);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  // A file-size limit (RLIMIT_FSIZE) then shows as a failed write, as a full disk does,
  // instead of ending the process.
  std::signal(SIGXFSZ, SIG_IGN);
  return quad::dds::run_process("recorder", [&] {
    quad::Recorder recorder(opt, ro);
    return quad::dds::declare_exit(recorder.run());
  });
}
