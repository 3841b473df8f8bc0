#include "fault_service.h"

#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/topics.h"
#include "quad/runtime/service.h"

namespace quad {

FaultService::FaultService(dds::Node& node, const Scenario& s, Mode mode)
    : lockstep_(mode == Mode::Lockstep) {
  for (const auto& v : s.vehicles) vehicles_.insert(v.id);
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const std::string bad =
        fault_rule_invalid(s.faults[i], lockstep_, vehicles_.count(s.faults[i].vehicle) > 0);
    if (!bad.empty())
      throw dds::ConfigError("scenario faults[" + std::to_string(i) + "] (" +
                             dds::describe(s.faults[i]) + "): " + bad);
  }
  rules_ = s.faults;
  table_.version(0);
  table_.seed(s.fault_seed);
  out_ = node.writer<quad_msgs::FaultTable, quad_msgs::FaultTablePubSubType>(
      dds::topics::kFaults, dds::profile(mode, "config", true));
  in_ = node.reader<quad_msgs::FaultCommand, quad_msgs::FaultCommandPubSubType>(
      dds::topics::kFaultCommand, dds::profile(mode, "config", false));
  publish();
  spdlog::info("faults in force (seed {}): {}", s.fault_seed, dds::describe(rules_));
}

void FaultService::publish() {
  table_.version(table_.version() + 1);
  table_.rules().clear();
  for (const FaultRule& r : rules_) table_.rules().push_back(dds::to_msg(r));
  out_.write(table_);
}

std::string FaultService::apply(const quad_msgs::FaultCommand& c) {
  const FaultRule r = dds::from_msg(c.rule());
  const auto same_link = [&](const FaultRule& o) {
    return o.topic == r.topic && o.reader == r.reader && o.vehicle == r.vehicle;
  };
  if (c.op() == "set") {
    const std::string bad = fault_rule_invalid(r, lockstep_, vehicles_.count(r.vehicle) > 0);
    if (!bad.empty()) return bad;
    bool replaced = false;
    for (FaultRule& o : rules_)
      if (same_link(o)) {
        o = r;
        replaced = true;
      }
    if (!replaced) {
      if (rules_.size() >= quad_msgs::kFaultRulesMax)
        return "at most " + std::to_string(quad_msgs::kFaultRulesMax) + " rules";
      rules_.push_back(r);
    }
    return "";
  }
  if (c.op() == "clear") {
    std::vector<FaultRule> kept;
    for (const FaultRule& o : rules_) {
      const bool match =
          r.topic.empty() || (o.topic == r.topic && (r.reader.empty() || o.reader == r.reader) &&
                              (r.vehicle < 0 || o.vehicle == r.vehicle));
      if (!match) kept.push_back(o);
    }
    rules_.swap(kept);
    return "";
  }
  return "unknown operation '" + c.op().to_string() + "' (set, clear)";
}

void FaultService::poll() {
  in_.take_each([&](const quad_msgs::FaultCommand& c) {
    const std::string error = apply(c);
    table_.last_from(c.from());
    table_.last_id(c.id());
    table_.last_error(error.substr(0, 255));
    publish();
    if (error.empty())
      spdlog::info("faults (version {}, from {}): {}", table_.version(), c.from().to_string(),
                   dds::describe(rules_));
    else
      spdlog::warn("fault command from {} refused: {}", c.from().to_string(), error);
  });
}

}  // namespace quad
