// quad_plant: the plant role (quad/roles/plant_service.h) as a DDS process, for a set of
// vehicles. Reads actuator (per vehicle the strongest writer alive wins: owner_arbiter.h) and
// the recorders' progress; writes measurement, truth and their recording feeds (record_truth,
// record_measurement),
// plant_status (the failsafe's phase changes), and reports its links. It starts the loop: it
// waits until its endpoints have matched (--expect) and the other processes are ready
// (--expect-ready, startup.h), so that every sample of step 0 reaches its readers at once.
// What it decides lives in PlantService; plant_process.h wires it, plant_loop.h keeps the clock.
#include "plant_process.h"
#include "quad/cli/cli.h"

int main(int argc, char** argv) {
  CLI::App app{
      "quad_plant: rigid-body quadrotor plant of eqs. (1)-(2) over DDS (measurement "
      "and truth from actuator)."};
  quad::cli::add_version(app);
  quad::dds::ServiceOptions opt;
  quad::dds::add_service_options(app, opt);
  int expect_ready = 0;
  app.add_option("--expect-ready", expect_ready,
                 "before step 0, wait until this many processes (services, monitors) have "
                 "announced on process_ready that all their endpoints matched")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  return quad::dds::run_process("plant", [&] { return quad::dds::run_plant(opt, expect_ready); });
}
