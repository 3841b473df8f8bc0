// A process's final status, machine-readable: what its `status:` log line says (the node's
// counters: deadline misses during the run and outside it, liveliness losses, incompatible QoS,
// lost samples, machine stalls in real time) and what its role adds (the plant: steps, wall
// time, steps/s, loop latency, state digest, refused commands, failsafe entries, crashes, per
// vehicle). Written as JSON to the file --status names (the launcher gives every process
// <out>/logs/<name>.status.json); the integration tests read these, not log wording.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quad/roles/latency_histogram.h"

namespace quad::dds {

class Node;

// {"role", "name", "finished", and the node's counters}.
nlohmann::json status_of(const Node& node, const std::string& role, const std::string& name,
                         bool finished);

// Writes `status` to `path` whole: a temporary file beside it, then renamed (a reader never
// sees half a file). Nothing when `path` is empty; a failure is logged, not thrown (the run's
// own outcome stands).
void write_status(const std::filesystem::path& path, const nlohmann::json& status);

// p50, p99 and max of `us` (microseconds), and their count: {"p50_us", "p99_us", "max_us",
// "count"} (nulls when empty).
nlohmann::json percentiles(std::vector<double> us);
// The same of a histogram of latencies (quad/roles/latency_histogram.h).
nlohmann::json percentiles(const roles::LatencyHistogram& h);

}  // namespace quad::dds
