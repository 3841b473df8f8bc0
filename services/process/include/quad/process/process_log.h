// The log of a quad_* process: spdlog with the project's format ("[time] [name] [level] text"),
// in colour on a terminal, never when NO_COLOR is set (https://no-color.org: set and not
// empty), always when CLICOLOR_FORCE is (NO_COLOR wins), and Fast DDS's own log (its warnings and
// errors, e.g. "Buffer is being invalidated, segment_size may be insufficient") routed through its
// log-consumer API into it as "Fast DDS <category>: <message>", counted by kind for the status
// file, never written raw to the terminal in Fast DDS's format.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace quad::dds {

// Sets the process's log up as above; `name` goes in every line. Call once, first.
// Whether what goes to `fd` is coloured: never when NO_COLOR is set, always when CLICOLOR_FORCE
// is (NO_COLOR wins), else when `fd` is a terminal.
bool colour_wanted(int fd);

void setup_process_log(const std::string& name);

// Fast DDS log entries seen so far: {"errors": n, "warnings": n, "infos": n,
// "shm_startup_warnings": n (of the warnings, the ones below)}.
nlohmann::json fastdds_log_counts();

// Fast DDS 2.9's shared-memory transport warns "Buffer is being invalidated, segment_size may
// be insufficient" once as it starts, whatever the segment's size: its init maps the segment
// by allocating one buffer of the whole segment, and the first real allocation recycles that
// buffer through the path that warns unconditionally (SharedMemManager's
// invalidate_if_not_processing). A participant about to start `n` such transports announces
// them here; that many of the warning are then logged at debug level only (and counted);
// every other one still goes out as a warning.
void expect_shm_startup_warnings(int n);

// Drains Fast DDS's log thread into ours (call before the process ends, so that nothing is
// lost and nothing is logged while the statics go).
void flush_fastdds_log();

}  // namespace quad::dds
