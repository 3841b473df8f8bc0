#include "scenario_faults.h"

namespace quad::scenario_detail {

std::vector<FaultRule> parse_faults(const Field& list, const std::set<int>& vehicles) {
  if (!list.node().IsSequence()) list.fail("must be a list of faults");
  std::vector<FaultRule> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Field f = list.at(i);
    f.require_map(
        {"topic", "reader", "vehicle", "delay", "jitter", "jitter_distribution", "loss", "burst"});
    FaultRule r;
    r.topic = f["topic"].text();
    if (f.has("reader")) r.reader = f.child("reader").text();
    if (!fault_topic_read_by(r.topic, "")) f["topic"].fail(fault_rule_invalid(r, false, true));
    if (!fault_topic_read_by(r.topic, r.reader))
      f.child("reader").fail(fault_rule_invalid(r, false, true));
    if (f.has("vehicle") &&
        !(f.child("vehicle").node().IsScalar() && f.child("vehicle").node().Scalar() == "all")) {
      r.vehicle = f.child("vehicle").integer();
      if (!vehicles.count(r.vehicle))
        f.child("vehicle").fail("no vehicle " + std::to_string(r.vehicle) + " in the scenario");
    }
    if (f.has("delay")) r.fault.delay_s = f.child("delay").number();
    if (f.has("jitter")) r.fault.jitter_s = f.child("jitter").number();
    if (f.has("jitter_distribution")) {
      const std::string d = f.child("jitter_distribution").text();
      if (d == "normal")
        r.fault.jitter = LinkFault::Jitter::Normal;
      else if (d != "uniform")
        f.child("jitter_distribution").fail("must be uniform or normal");
    }
    if (f.has("loss")) r.fault.loss = f.child("loss").number();
    if (f.has("burst")) {
      const Field b = f.child("burst");
      b.require_map({"enter", "exit", "loss_good", "loss_bad"});
      r.fault.burst_enter = b["enter"].number();
      r.fault.burst_exit = b["exit"].number();
      if (b.has("loss_good")) r.fault.loss_good = b.child("loss_good").number();
      if (b.has("loss_bad")) r.fault.loss_bad = b.child("loss_bad").number();
    }
    const std::string bad = r.fault.invalid();
    if (!bad.empty()) f.fail(bad);
    for (const FaultRule& o : out)
      if (o.topic == r.topic && o.reader == r.reader && o.vehicle == r.vehicle)
        f.fail("a second fault on the same link (topic, reader, vehicle)");
    out.push_back(r);
  }
  return out;
}

}  // namespace quad::scenario_detail
