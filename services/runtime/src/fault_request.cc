#include "quad/runtime/fault_request.h"

#include <cmath>
#include <set>

#include "quad/dds/fault_codec.h"
#include "quad/runtime/service.h"

namespace quad::dds {
namespace {

std::string name(const std::string& field, FieldNames names) {
  if (names == FieldNames::Json) return field;
  std::string o = "--" + field;
  for (char& c : o)
    if (c == '_') c = '-';
  return o;
}

int vehicle_of(const std::string& v, FieldNames names) {
  if (v == "all") return -1;
  try {
    std::size_t used = 0;
    const int id = std::stoi(v, &used);
    if (used == v.size() && id >= 0) return id;
  } catch (const std::exception&) {
  }
  throw ConfigError(name("vehicle", names) + " '" + v + "': a vehicle id (>= 0) or all");
}

}  // namespace

double parse_duration(const std::string& text, const std::string& field) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    throw ConfigError(field + " '" + text + "': not a duration (e.g. 20ms, 0.5s)");
  }
  std::string unit = text.substr(used);
  unit.erase(0, unit.find_first_not_of(' '));
  double scale = 1.0;
  if (unit == "ms")
    scale = 1e-3;
  else if (unit == "us")
    scale = 1e-6;
  else if (unit != "s" && !unit.empty())
    throw ConfigError(field + " '" + text + "': unknown unit '" + unit + "' (s, ms, us)");
  if (!std::isfinite(x) || x < 0) throw ConfigError(field + " '" + text + "': must be >= 0");
  return x * scale;
}

FaultRule rule_of(const FaultRequest& q, bool set, FieldNames names) {
  FaultRule r;
  r.topic = q.topic;
  r.reader = q.reader;
  r.vehicle = vehicle_of(q.vehicle, names);
  if (set) {
    if (q.topic.empty()) throw ConfigError(name("topic", names) + " is required");
    if (q.jitter_dist != "uniform" && q.jitter_dist != "normal")
      throw ConfigError(name("jitter_dist", names) + " '" + q.jitter_dist + "': uniform or normal");
    const std::pair<const char*, double> probabilities[] = {{"loss", q.loss},
                                                            {"burst_enter", q.burst_enter},
                                                            {"burst_exit", q.burst_exit},
                                                            {"loss_good", q.loss_good},
                                                            {"loss_bad", q.loss_bad}};
    for (const auto& [field, p] : probabilities)
      if (!(p >= 0.0 && p <= 1.0))  // NaN fails too
        throw ConfigError(name(field, names) + ": a probability in [0, 1], got " +
                          std::to_string(p));
    r.fault.delay_s = parse_duration(q.delay, name("delay", names));
    r.fault.jitter_s = parse_duration(q.jitter, name("jitter", names));
    r.fault.jitter =
        q.jitter_dist == "normal" ? LinkFault::Jitter::Normal : LinkFault::Jitter::Uniform;
    r.fault.loss = q.loss;
    r.fault.burst_enter = q.burst_enter;
    r.fault.burst_exit = q.burst_exit;
    r.fault.loss_good = q.loss_good;
    r.fault.loss_bad = q.loss_bad;
    if (const std::string bad = fault_rule_invalid(r, false, true); !bad.empty())
      throw ConfigError(bad);
  } else if (q.topic.empty() && (!q.reader.empty() || r.vehicle >= 0)) {
    throw ConfigError("clear: " + name("reader", names) + " and " + name("vehicle", names) +
                      " need " + name("topic", names));
  }
  return r;
}

FaultRequest fault_request_of(const nlohmann::json& j) {
  if (!j.is_object()) throw ConfigError("a JSON object of the fault's fields is expected");
  FaultRequest q;
  const auto text = [&](const std::string& key, std::string& out, bool seconds_allowed) {
    const nlohmann::json& v = j.at(key);
    if (v.is_string())
      out = v.get<std::string>();
    else if (seconds_allowed && v.is_number())
      out = std::to_string(v.get<double>());
    else
      throw ConfigError(key + ": " + (seconds_allowed ? "text or a number of seconds" : "text") +
                        " expected, got " + v.dump());
  };
  const auto number = [&](const std::string& key, double& out) {
    const nlohmann::json& v = j.at(key);
    if (!v.is_number()) throw ConfigError(key + ": a number expected, got " + v.dump());
    out = v.get<double>();
  };
  static const std::set<std::string> known = {"topic",      "reader",      "vehicle", "delay",
                                              "jitter",     "jitter_dist", "loss",    "burst_enter",
                                              "burst_exit", "loss_good",   "loss_bad"};
  for (const auto& item : j.items())
    if (!known.count(item.key()))
      throw ConfigError("unknown field '" + item.key() +
                        "' (topic, reader, vehicle, delay, jitter, jitter_dist, loss, "
                        "burst_enter, burst_exit, loss_good, loss_bad)");
  if (j.contains("topic")) text("topic", q.topic, false);
  if (j.contains("reader")) text("reader", q.reader, false);
  if (j.contains("vehicle")) {
    const nlohmann::json& v = j.at("vehicle");
    if (v.is_number_integer())
      q.vehicle = std::to_string(v.get<long long>());
    else
      text("vehicle", q.vehicle, false);
  }
  if (j.contains("delay")) text("delay", q.delay, true);
  if (j.contains("jitter")) text("jitter", q.jitter, true);
  if (j.contains("jitter_dist")) text("jitter_dist", q.jitter_dist, false);
  if (j.contains("loss")) number("loss", q.loss);
  if (j.contains("burst_enter")) number("burst_enter", q.burst_enter);
  if (j.contains("burst_exit")) number("burst_exit", q.burst_exit);
  if (j.contains("loss_good")) number("loss_good", q.loss_good);
  if (j.contains("loss_bad")) number("loss_bad", q.loss_bad);
  return q;
}

quad_msgs::FaultCommand fault_command(const std::string& op, const FaultRule& r,
                                      const std::string& from, unsigned long long id) {
  quad_msgs::FaultCommand c;
  c.from(from.substr(0, 64));
  c.id(id);
  c.op(op);
  c.rule(to_msg(r));
  return c;
}

nlohmann::json fault_table_json(const quad_msgs::FaultTable& t) {
  nlohmann::json rules = nlohmann::json::array();
  for (const FaultRule& r : from_msg(t))
    rules.push_back(
        {{"topic", r.topic},
         {"reader", r.reader},
         {"vehicle", r.vehicle},
         {"delay_s", r.fault.delay_s},
         {"jitter_s", r.fault.jitter_s},
         {"jitter_dist", r.fault.jitter == LinkFault::Jitter::Normal ? "normal" : "uniform"},
         {"loss", r.fault.loss},
         {"burst_enter", r.fault.burst_enter},
         {"burst_exit", r.fault.burst_exit},
         {"loss_good", r.fault.loss_good},
         {"loss_bad", r.fault.loss_bad},
         {"text", describe(r)}});
  return {{"version", t.version()}, {"seed", t.seed()},
          {"rules", rules},         {"last_from", t.last_from().to_string()},
          {"last_id", t.last_id()}, {"last_error", t.last_error().to_string()}};
}

}  // namespace quad::dds
