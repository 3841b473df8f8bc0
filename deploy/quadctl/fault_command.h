// quadctl fault set|clear|list: a change to the run's fault table, sent to the run's launcher
// (which holds the table: deploy/launcher/fault_service.h) on fault_command; the answer is the
// table on `faults`, printed. Exit: 0 done, 1 no launcher answered, 2 bad input or refused.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "quad/faults/link_fault.h"
#include "quad/runtime/fault_request.h"
#include "tool_node.h"

namespace quad::faultctl {

// The options of `fault set` and `fault clear`, as given (quad/runtime/fault_request.h: the same
// fields as the dashboard's POST /api/faults, and checked by the same rule_of).
using Options = dds::FaultRequest;
void add_set_options(CLI::App* set, Options& o);
void add_clear_options(CLI::App* clear, Options& o);

using Run = quadctl::Target;
enum class Op { Set, Clear, List };
// Sends the command (List: none) and prints the table that answers it.
int send(Op op, const FaultRule& rule, const Run& run);

}  // namespace quad::faultctl
