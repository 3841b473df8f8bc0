// The monitor's terminal view: a table with one row per vehicle and a fleet line, at most 80
// columns (readable over ssh), colour for state when asked (red: diverged or a stale link,
// green: settled); and the plain log line used when the output is not a terminal.
// Formats a Snapshot (std and snprintf); prints nothing.
#pragma once

#include <string>

#include "quad/monitor/fleet_monitor.h"

namespace quad {

struct TerminalViewOptions {
  bool colour = true;     // ANSI colours
  int max_vehicles = 64;  // rows shown; the rest are summed up in one line
};

// The table, lines ending in '\n', no cursor movement (the caller clears or scrolls).
std::string render_table(const Snapshot& s, const TerminalViewOptions& o = {});

// One line for logs: "t=12.3 s settled 8/8 diverged 0 |dp| max 1.2e-03 m rms 4.0e-04 m ...".
std::string render_log_line(const Snapshot& s);

}  // namespace quad
