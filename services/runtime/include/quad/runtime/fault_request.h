// A change to the run's fault table as a user words it: `quadctl fault set|clear` (its options)
// and the dashboard's POST /api/faults (the same fields in JSON). Both become the FaultRule
// that the launcher's table takes (deploy/launcher/fault_service.h), which checks it again
// against the run's mode and vehicles; here the words are checked.
//   topic        measurement, estimate, attitude_setpoint or actuator (clear: "" for all)
//   reader       observer, position, attitude or plant; "" every reader of the topic
//   vehicle      "all" or a vehicle id
//   delay, jitter            durations: "20ms", "500us", "0.02s", "0.02" (seconds)
//   jitter_dist  "uniform" on [0, jitter], or "normal": |N(0, jitter)|
//   loss                     independent loss probability
//   burst_enter, burst_exit, loss_good, loss_bad   bursty (Gilbert-Elliott) loss
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "Quad.h"
#include "quad/faults/link_fault.h"

namespace quad::dds {

struct FaultRequest {
  std::string topic, reader, vehicle = "all", delay = "0", jitter = "0", jitter_dist = "uniform";
  double loss = 0.0, burst_enter = 0.0, burst_exit = 1.0, loss_good = 0.0, loss_bad = 1.0;
};

// How a field is named in messages: as a command-line option ("--jitter-dist") or as a JSON
// key ("jitter_dist").
enum class FieldNames { Options, Json };

// The rule the request describes (`set`: with its fault, checked; clear: which rules);
// throws ConfigError naming the field that is wrong.
FaultRule rule_of(const FaultRequest& q, bool set, FieldNames names = FieldNames::Options);

// "20ms", "20 ms", "500us", "0.02s", "0.02" (seconds) -> seconds; throws ConfigError naming
// `field` for text that is not a duration >= 0.
double parse_duration(const std::string& text, const std::string& field);

// The request in a JSON object of the fields above (vehicle: "all", or an id as a number or
// text; delay and jitter: text, or a number of seconds). Throws ConfigError naming an unknown
// key or a value of the wrong type; fields left out keep their defaults.
FaultRequest fault_request_of(const nlohmann::json& j);

// The command for the launcher's table: op "set" or "clear", from `from` (who asks), request
// number `id`.
quad_msgs::FaultCommand fault_command(const std::string& op, const FaultRule& r,
                                      const std::string& from, unsigned long long id);

// The table as JSON: {"version", "seed", "rules": [{topic, reader, vehicle (-1: all),
// delay_s, jitter_s, jitter_dist, loss, burst_enter, burst_exit, loss_good, loss_bad,
// text}], "last_from", "last_id", "last_error"}.
nlohmann::json fault_table_json(const quad_msgs::FaultTable& t);

}  // namespace quad::dds
