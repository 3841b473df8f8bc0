// quadctl: changes a running fleet while it flies: its faults (fault_command.h), and bad
// samples for its input guards to refuse (inject.h).
//   quadctl fault set --topic measurement --vehicle 2 --delay 20ms --jitter 5ms --loss 0.1
//   quadctl fault clear [--topic T [--reader R] [--vehicle N]]
//   quadctl fault list
//   quadctl inject --topic measurement --kind nan --vehicle 0 --count 20
// Exit: 0 done, 1 no launcher answered (fault) or no sample came (inject), 2 bad input or
// refused.
#include <spdlog/spdlog.h>

#include <iostream>

#include "fault_command.h"
#include "inject.h"
#include "quad/cli/cli.h"
#include "quad/process/process_log.h"

using namespace quad;

int main(int argc, char** argv) {
  CLI::App app{
      "quadctl: changes a flying fleet: its faults (through the run's launcher), and "
      "bad samples injected into its loop topics."};
  quad::cli::add_version(app);
  app.require_subcommand(1);
  faultctl::Run run;
  std::string log_level = "warn";
  app.add_option("--security", run.security,
                 "DDS Security folder of the run (deploy/security/make_security.sh): quadctl "
                 "authenticates with its own identity");
  cli::add_domain_option(app, run.domain, "DDS domain id of the run");
  app.add_option("--run-id", run.run_id,
                 "the run addressed (quad_launch prints it; logs/launch.status.json run_id); "
                 "*: every run on the domain")
      ->capture_default_str();
  app.add_option("--discovery", run.discovery,
                 "the run's discovery (quad_launch --discovery): localhost, reached on "
                 "127.0.0.1; network, on every network of the machine (a run across machines)")
      ->check(CLI::IsMember({"localhost", "network"}))
      ->capture_default_str();
  cli::add_qos_option(app, run.qos);
  app.add_option("--timeout", run.timeout_s, "seconds to wait for the launcher's answer")
      ->check(quad::cli::positive())
      ->capture_default_str();
  cli::add_log_level_option(app, log_level);
  auto* fault = app.add_subcommand("fault", "the faults injected into the loop's links");
  fault->require_subcommand(1);
  faultctl::Options fo;
  auto* set = fault->add_subcommand("set", "add a fault, or replace the one on that link");
  faultctl::add_set_options(set, fo);
  auto* clear =
      fault->add_subcommand("clear", "remove faults: all, or a topic's (of a reader, a vehicle)");
  faultctl::add_clear_options(clear, fo);
  fault->add_subcommand("list", "print the faults in force");
  auto* inj = app.add_subcommand(
      "inject",
      "write bad copies of a vehicle's latest real sample on a loop topic (the "
      "readers' input guards refuse, count and report them); exit 1 if no sample came");
  inject::Options io;
  inject::add_options(inj, io);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  quad::dds::setup_process_log("quadctl");  // NO_COLOR, Fast DDS's log in ours
  spdlog::set_level(spdlog::level::from_str(log_level));
  try {
    if (inj->parsed()) {
      inject::resolve(io, run.timeout_s);
      return inject::run(io, run);
    }
    if (fault->got_subcommand("list")) return faultctl::send(faultctl::Op::List, {}, run);
    const bool setting = set->parsed();
    return faultctl::send(setting ? faultctl::Op::Set : faultctl::Op::Clear,
                          quad::dds::rule_of(fo, setting), run);
  } catch (const std::exception& e) {
    std::cerr << "quadctl: " << e.what() << "\n";
    return code(Exit::BadInput);
  }
}
