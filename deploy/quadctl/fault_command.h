// quadctl fault set|clear|list: a change to the run's fault table, sent to the run's launcher
// (which holds the table: deploy/launcher/fault_service.h) on fault_command; the answer is the
// table on `faults`, printed. Exit: 0 done, 1 no launcher answered, 2 bad input or refused.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "quad/faults/link_fault.h"

namespace quad::faultctl {

// The options of `fault set` and `fault clear`, as given.
struct Options {
  std::string topic, reader, vehicle = "all", delay = "0", jitter = "0", jitter_dist = "uniform";
  double loss = 0.0, burst_enter = 0.0, burst_exit = 1.0, loss_good = 0.0, loss_bad = 1.0;
};
void add_set_options(CLI::App* set, Options& o);
void add_clear_options(CLI::App* clear, Options& o);

// The rule the options describe (`set`: with its fault, checked; clear: which rules);
// throws ConfigError naming the option that is wrong.
FaultRule rule_of(const Options& o, bool set);

// "20ms", "20 ms", "500us", "0.02s", "0.02" (seconds) -> seconds; throws naming the option.
double parse_duration(const std::string& text, const char* option);

// Where the run is and how long to wait for its launcher's answer.
struct Run {
  int domain = 0;
  std::string run_id = "*";  // the run addressed; "*": every run on the domain
  std::filesystem::path qos, security;
  double timeout_s = 10.0;
};
enum class Op { Set, Clear, List };
// Sends the command (List: none) and prints the table that answers it.
int send(Op op, const FaultRule& rule, const Run& run);

}  // namespace quad::faultctl
