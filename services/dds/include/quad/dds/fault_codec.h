// Fault rules to and from their messages (Quad.idl FaultRuleMsg, FaultTable), and as text.
#pragma once

#include <string>
#include <vector>

#include "Quad.h"
#include "quad/faults/link_fault.h"

namespace quad::dds {

inline FaultRule from_msg(const quad_msgs::FaultRuleMsg& m) {
  FaultRule r;
  r.topic = m.topic().to_string();
  r.reader = m.reader().to_string();
  r.vehicle = m.vehicle_id();
  r.fault.delay_s = m.delay_s();
  r.fault.jitter_s = m.jitter_s();
  r.fault.jitter = m.jitter() == 1 ? LinkFault::Jitter::Normal : LinkFault::Jitter::Uniform;
  r.fault.loss = m.loss();
  r.fault.burst_enter = m.burst_enter();
  r.fault.burst_exit = m.burst_exit();
  r.fault.loss_good = m.loss_good();
  r.fault.loss_bad = m.loss_bad();
  return r;
}

inline quad_msgs::FaultRuleMsg to_msg(const FaultRule& r) {
  quad_msgs::FaultRuleMsg m;
  m.topic(r.topic);
  m.reader(r.reader);
  m.vehicle_id(r.vehicle);
  m.delay_s(r.fault.delay_s);
  m.jitter_s(r.fault.jitter_s);
  m.jitter(r.fault.jitter == LinkFault::Jitter::Normal ? 1 : 0);
  m.loss(r.fault.loss);
  m.burst_enter(r.fault.burst_enter);
  m.burst_exit(r.fault.burst_exit);
  m.loss_good(r.fault.loss_good);
  m.loss_bad(r.fault.loss_bad);
  return m;
}

inline std::vector<FaultRule> from_msg(const quad_msgs::FaultTable& t) {
  std::vector<FaultRule> out;
  for (const auto& m : t.rules()) out.push_back(from_msg(m));
  return out;
}

// "measurement -> attitude, vehicle 2: delay 20 ms + uniform jitter 5 ms, loss 10 %".
inline std::string describe(const FaultRule& r) {
  return r.topic + (r.reader.empty() ? "" : " -> " + r.reader) +
         (r.vehicle < 0 ? ", every vehicle" : ", vehicle " + std::to_string(r.vehicle)) + ": " +
         r.fault.describe();
}
inline std::string describe(const std::vector<FaultRule>& rules) {
  if (rules.empty()) return "none";
  std::string out;
  for (const auto& r : rules) out += (out.empty() ? "" : "; ") + describe(r);
  return out;
}

}  // namespace quad::dds
