// quadctl: changes a running fleet while it flies: its faults, and bad samples for its input
// guards to refuse.
//   quadctl fault set --topic measurement --vehicle 2 --delay 20ms --jitter 5ms --loss 0.1
//   quadctl fault clear [--topic T [--reader R] [--vehicle N]]
//   quadctl fault list
//   quadctl inject --topic measurement --kind nan --vehicle 0 --count 20   (inject.h)
// The launcher of the run holds the fault table (it lives as long as the run); quadctl sends
// it a command on fault_command, waits for the table that answers it on `faults`, and prints
// the faults in force. Exit: 0 done, 1 no launcher answered, 2 bad input or refused.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "QuadPubSubTypes.h"
#include "inject.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/node.h"
#include "quad/dds/service.h"
#include "quad/dds/topics.h"

using namespace quad;
using namespace quad::dds;

namespace {

// "20ms", "20 ms", "500us", "0.02s", "0.02" (seconds) -> seconds; throws naming the option.
double parse_duration(const std::string& text, const char* option) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    throw ConfigError(std::string(option) + " '" + text + "': not a duration (e.g. 20ms, 0.5s)");
  }
  std::string unit = text.substr(used);
  unit.erase(0, unit.find_first_not_of(' '));
  double scale = 1.0;
  if (unit == "ms")
    scale = 1e-3;
  else if (unit == "us")
    scale = 1e-6;
  else if (unit != "s" && !unit.empty())
    throw ConfigError(std::string(option) + " '" + text + "': unknown unit '" + unit +
                      "' (s, ms, us)");
  if (!std::isfinite(x) || x < 0)
    throw ConfigError(std::string(option) + " '" + text + "': must be >= 0");
  return x * scale;
}

int vehicle_of(const std::string& v) {
  if (v == "all") return -1;
  try {
    std::size_t used = 0;
    const int id = std::stoi(v, &used);
    if (used == v.size() && id >= 0) return id;
  } catch (const std::exception&) {
  }
  throw ConfigError("--vehicle '" + v + "': a vehicle id (>= 0) or all");
}

void print(const quad_msgs::FaultTable& t) {
  const std::vector<FaultRule> rules = from_msg(t);
  std::cout << "faults in force (version " << t.version() << ", seed " << t.seed()
            << "): " << (rules.empty() ? "none" : "") << "\n";
  for (const FaultRule& r : rules) std::cout << "  " << describe(r) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "quadctl: changes a flying fleet: its faults (through the run's launcher), and "
      "bad samples injected into its loop topics."};
  app.require_subcommand(1);
  int domain = 0;
  std::filesystem::path qos;
  double timeout = 10.0;
  std::string log_level = "warn";
  std::filesystem::path security;
  app.add_option("--security", security,
                 "DDS Security folder of the run (deploy/security/make_security.sh): quadctl "
                 "authenticates with its own identity");
  app.add_option("-D,--domain", domain, "DDS domain id of the run")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("-q,--qos", qos,
                 "Fast DDS XML QoS profiles (default: quad_qos.xml beside the executable)");
  app.add_option("--timeout", timeout, "seconds to wait for the launcher's answer")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("-l,--log-level", log_level, "trace, debug, info, warn, error, off")
      ->capture_default_str();
  auto* fault = app.add_subcommand("fault", "the faults injected into the loop's links");
  fault->require_subcommand(1);
  std::string topic, reader, vehicle = "all", delay = "0", jitter = "0", jitter_dist = "uniform";
  double loss = 0.0, burst_enter = 0.0, burst_exit = 1.0, loss_good = 0.0, loss_bad = 1.0;
  auto* set = fault->add_subcommand("set", "add a fault, or replace the one on that link");
  set->add_option("--topic", topic, "measurement, estimate, attitude_setpoint or actuator")
      ->required();
  set->add_option(
      "--reader", reader,
      "only at this reader (observer, position, attitude, plant); default every reader");
  set->add_option("--vehicle", vehicle, "a vehicle id, or all")->capture_default_str();
  set->add_option("--delay", delay, "latency added (20ms, 0.02s, ...)")->capture_default_str();
  set->add_option("--jitter", jitter, "random latency added on top")->capture_default_str();
  set->add_option("--jitter-dist", jitter_dist, "uniform on [0, jitter], or normal: |N(0, jitter)|")
      ->check(CLI::IsMember({"uniform", "normal"}))
      ->capture_default_str();
  set->add_option("--loss", loss, "independent loss probability (real time only)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--burst-enter", burst_enter,
                  "bursty loss (Gilbert-Elliott): P(good -> bad) per sample; 0 off")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--burst-exit", burst_exit, "P(bad -> good) per sample")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--loss-good", loss_good, "loss probability in the good state")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--loss-bad", loss_bad, "loss probability in the bad state")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  auto* clear =
      fault->add_subcommand("clear", "remove faults: all, or a topic's (of a reader, a vehicle)");
  clear->add_option("--topic", topic, "only this topic's");
  clear->add_option("--reader", reader, "only at this reader");
  clear->add_option("--vehicle", vehicle, "only this vehicle's (or all)")->capture_default_str();
  fault->add_subcommand("list", "print the faults in force");
  auto* inj = app.add_subcommand(
      "inject",
      "write bad copies of a vehicle's latest real sample on a loop topic (the "
      "readers' input guards refuse, count and report them); exit 1 if no sample came");
  inject::Options io;
  std::string kind = "nan", mode = "realtime";
  inj->add_option("--topic", io.topic, "measurement, estimate, attitude_setpoint or actuator")
      ->required()
      ->check(CLI::IsMember({"measurement", "estimate", "attitude_setpoint", "actuator"}));
  inj->add_option("--kind", kind,
                  "nan, inf (first number of the sample), quaternion (norm 1.5), past, future "
                  "(step moved by --steps), unknown-vehicle (id --as-vehicle)")
      ->check(CLI::IsMember({"nan", "inf", "quaternion", "past", "future", "unknown-vehicle"}))
      ->capture_default_str();
  inj->add_option("--vehicle", io.vehicle, "the vehicle whose samples are copied")
      ->capture_default_str();
  inj->add_option("--as-vehicle", io.unknown_id, "unknown-vehicle: the id written instead")
      ->capture_default_str();
  inj->add_option("--steps", io.steps, "past, future: steps the step number moves")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  inj->add_option("--count", io.count, "samples written")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  inj->add_option("--period", io.period_s, "seconds between two")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  inj->add_option("--mode", mode, "the run's mode (its QoS profiles): realtime or lockstep")
      ->check(CLI::IsMember({"realtime", "lockstep"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  try {
    if (inj->parsed()) {
      io.kind = inject::kind_of(kind);
      io.lockstep = mode == "lockstep";
      io.timeout_s = timeout;
      return inject::run(io, domain, qos, security);
    }
    quad_msgs::FaultCommand cmd;
    char host[32] = {};
    ::gethostname(host, sizeof host - 1);
    cmd.from(("quadctl@" + std::string(host)).substr(0, 48) + ":" + std::to_string(::getpid()));
    cmd.id(1);
    const bool listing = fault->got_subcommand("list");
    if (!listing) {
      FaultRule r;
      r.topic = topic;
      r.reader = reader;
      r.vehicle = vehicle_of(vehicle);
      if (set->parsed()) {
        r.fault.delay_s = parse_duration(delay, "--delay");
        r.fault.jitter_s = parse_duration(jitter, "--jitter");
        r.fault.jitter =
            jitter_dist == "normal" ? LinkFault::Jitter::Normal : LinkFault::Jitter::Uniform;
        r.fault.loss = loss;
        r.fault.burst_enter = burst_enter;
        r.fault.burst_exit = burst_exit;
        r.fault.loss_good = loss_good;
        r.fault.loss_bad = loss_bad;
        if (const std::string bad = fault_rule_invalid(r, false, true); !bad.empty())
          throw ConfigError(bad);
      } else if (topic.empty() && (!reader.empty() || r.vehicle >= 0)) {
        throw ConfigError("clear: --reader and --vehicle need --topic");
      }
      cmd.op(set->parsed() ? "set" : "clear");
      cmd.rule(to_msg(r));
    }
    NodeOptions no;
    no.participant.domain = domain;
    no.participant.qos_file = qos.empty() ? default_qos_file() : qos;
    no.participant.name = "quadctl";
    no.participant.security_dir = security;
    no.participant.security_role = "quadctl";
    Node node(no);
    auto tables = node.reader<quad_msgs::FaultTable, quad_msgs::FaultTablePubSubType>(
        topics::kFaults, profile(Mode::Lockstep, "config", false));
    Writer<quad_msgs::FaultCommand> commands;
    if (!listing)
      commands = node.writer<quad_msgs::FaultCommand, quad_msgs::FaultCommandPubSubType>(
          topics::kFaultCommand, profile(Mode::Lockstep, "config", true));
    const auto t0 = std::chrono::steady_clock::now();
    const auto late = [&] {
      return std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(timeout);
    };
    bool sent = false;
    while (!late()) {
      quad_msgs::FaultTable latest;
      bool got = false;
      tables.take_each([&](const quad_msgs::FaultTable& t) {
        latest = t;
        got = true;
      });
      if (got && listing) {
        print(latest);
        return 0;
      }
      if (got && sent && latest.last_from() == cmd.from() && latest.last_id() == cmd.id()) {
        if (latest.last_error().size() > 0) {
          std::cerr << "quadctl: refused by the launcher: " << latest.last_error().to_string()
                    << "\n";
          return 2;
        }
        print(latest);
        return 0;
      }
      if (!listing && !sent && commands.status().matched > 0) {
        commands.write(cmd);
        sent = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::cerr << "quadctl: no answer from a launcher on domain " << domain << " after " << timeout
              << " s (the run's quad_launch holds the faults; is it running, on this domain?)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "quadctl: " << e.what() << "\n";
    return 2;
  }
}
