#include "fault_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"
#include "quad/runtime/fault_request.h"
#include "quad/runtime/service.h"

namespace quad::faultctl {

using namespace quad::dds;

namespace {

void print(const quad_msgs::FaultTable& t) {
  const std::vector<FaultRule> rules = from_msg(t);
  std::cout << "faults in force (version " << t.version() << ", seed " << t.seed()
            << "): " << (rules.empty() ? "none" : "") << "\n";
  for (const FaultRule& r : rules) std::cout << "  " << describe(r) << "\n";
}

}  // namespace

void add_set_options(CLI::App* set, Options& o) {
  set->add_option("--topic", o.topic, "measurement, estimate, attitude_setpoint or actuator")
      ->required();
  set->add_option(
      "--reader", o.reader,
      "only at this reader (observer, position, attitude, plant); default every reader");
  set->add_option("--vehicle", o.vehicle, "a vehicle id, or all")->capture_default_str();
  set->add_option("--delay", o.delay, "latency added (20ms, 0.02s, ...)")->capture_default_str();
  set->add_option("--jitter", o.jitter, "random latency added on top")->capture_default_str();
  set->add_option("--jitter-dist", o.jitter_dist,
                  "uniform on [0, jitter], or normal: |N(0, jitter)|")
      ->check(CLI::IsMember({"uniform", "normal"}))
      ->capture_default_str();
  set->add_option("--loss", o.loss, "independent loss probability (real time only)")
      ->check(quad::cli::range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--burst-enter", o.burst_enter,
                  "bursty loss (Gilbert-Elliott): P(good -> bad) per sample; 0 off")
      ->check(quad::cli::range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--burst-exit", o.burst_exit, "P(bad -> good) per sample")
      ->check(quad::cli::range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--loss-good", o.loss_good, "loss probability in the good state")
      ->check(quad::cli::range(0.0, 1.0))
      ->capture_default_str();
  set->add_option("--loss-bad", o.loss_bad, "loss probability in the bad state")
      ->check(quad::cli::range(0.0, 1.0))
      ->capture_default_str();
}

void add_clear_options(CLI::App* clear, Options& o) {
  clear->add_option("--topic", o.topic, "only this topic's");
  clear->add_option("--reader", o.reader, "only at this reader");
  clear->add_option("--vehicle", o.vehicle, "only this vehicle's (or all)")->capture_default_str();
}

int send(Op op, const FaultRule& rule, const Run& run) {
  const bool listing = op == Op::List;
  char host[32] = {};
  ::gethostname(host, sizeof host - 1);
  const quad_msgs::FaultCommand cmd = fault_command(
      listing         ? ""
      : op == Op::Set ? "set"
                      : "clear",
      rule, ("quadctl@" + std::string(host)).substr(0, 48) + ":" + std::to_string(::getpid()), 1);
  Node node(quadctl::tool_node_options("quadctl", run));
  auto tables = node.reader<quad_msgs::FaultTable, quad_msgs::FaultTablePubSubType>(
      topics::kFaults, profile(Mode::Lockstep, "config", false));
  Writer<quad_msgs::FaultCommand> commands;
  if (!listing)
    commands = node.writer<quad_msgs::FaultCommand, quad_msgs::FaultCommandPubSubType>(
        topics::kFaultCommand, profile(Mode::Lockstep, "config", true));
  const auto t0 = std::chrono::steady_clock::now();
  const auto late = [&] {
    return std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(run.timeout_s);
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
      return code(Exit::Ok);
    }
    if (got && sent && latest.last_from() == cmd.from() && latest.last_id() == cmd.id()) {
      if (latest.last_error().size() > 0) {
        std::cerr << "quadctl: refused by the launcher: " << latest.last_error().to_string()
                  << "\n";
        return code(Exit::BadInput);
      }
      print(latest);
      return code(Exit::Ok);
    }
    if (!listing && !sent && commands.status().matched > 0) {
      commands.write(cmd);
      sent = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::cerr << "quadctl: no answer from a launcher on domain " << run.domain << " after "
            << run.timeout_s
            << " s (the run's quad_launch holds the faults; is it running, on this domain?)\n";
  return code(Exit::Failed);
}

}  // namespace quad::faultctl
