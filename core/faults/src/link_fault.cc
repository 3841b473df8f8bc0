#include "quad/faults/link_fault.h"

#include <cmath>
#include <cstdio>

namespace quad {

double LinkFault::mean_loss() const {
  if (!bursty()) return loss;
  // Stationary probability of the bad state: enter / (enter + exit).
  const double pi_bad = burst_enter / (burst_enter + burst_exit);
  return (1.0 - pi_bad) * loss_good + pi_bad * loss_bad;
}

std::string LinkFault::invalid() const {
  const auto prob = [](double p) { return std::isfinite(p) && p >= 0.0 && p <= 1.0; };
  if (!std::isfinite(delay_s) || delay_s < 0.0 || delay_s > 10.0)
    return "delay must be in [0, 10] s";
  if (!std::isfinite(jitter_s) || jitter_s < 0.0 || jitter_s > 10.0)
    return "jitter must be in [0, 10] s";
  if (!prob(loss)) return "loss must be in [0, 1]";
  if (!prob(burst_enter) || !prob(burst_exit) || !prob(loss_good) || !prob(loss_bad))
    return "burst probabilities must be in [0, 1]";
  if (bursty() && burst_exit <= 0.0) return "burst_exit must be > 0 (else a burst never ends)";
  if (bursty() && loss > 0.0) return "give either loss (independent) or a burst model, not both";
  return "";
}

std::string LinkFault::describe() const {
  if (!any()) return "none";
  std::string out;
  char buf[160];
  if (delay_s > 0.0 || jitter_s > 0.0) {
    std::snprintf(buf, sizeof buf, "delay %.3g ms", delay_s * 1e3);
    out += buf;
    if (jitter_s > 0.0) {
      std::snprintf(buf, sizeof buf, " + %s jitter %.3g ms",
                    jitter == Jitter::Uniform ? "uniform" : "normal", jitter_s * 1e3);
      out += buf;
    }
  }
  if (loss > 0.0) {
    std::snprintf(buf, sizeof buf, "%sloss %.3g %%", out.empty() ? "" : ", ", loss * 100.0);
    out += buf;
  }
  if (bursty()) {
    std::snprintf(buf, sizeof buf, "%sbursty loss (enter %.3g, exit %.3g; mean %.3g %%)",
                  out.empty() ? "" : ", ", burst_enter, burst_exit, mean_loss() * 100.0);
    out += buf;
  }
  return out;
}

bool fault_topic_read_by(const std::string& topic, const std::string& reader) {
  if (topic == "measurement") return reader.empty() || reader == "observer" || reader == "attitude";
  if (topic == "estimate") return reader.empty() || reader == "position";
  if (topic == "attitude_setpoint") return reader.empty() || reader == "attitude";
  if (topic == "actuator") return reader.empty() || reader == "plant" || reader == "observer";
  return false;
}

std::string fault_rule_invalid(const FaultRule& r, bool lockstep, bool vehicle_known) {
  if (!fault_topic_read_by(r.topic, ""))
    return "'" + r.topic +
           "' is not a loop topic with readers (measurement, estimate, "
           "attitude_setpoint, actuator)";
  if (!fault_topic_read_by(r.topic, r.reader)) return "'" + r.reader + "' does not read " + r.topic;
  if (r.vehicle >= 0 && !vehicle_known)
    return "no vehicle " + std::to_string(r.vehicle) + " in the run";
  const std::string bad = r.fault.invalid();
  if (!bad.empty()) return bad;
  if (lockstep && (r.fault.loss > 0.0 || r.fault.bursty()))
    return "loss needs real time: a lock-step loop waits for every sample, so a lost one stops "
           "it (delay is fine)";
  return "";
}

FaultDecision LinkFaultState::next() {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FaultDecision d;
  // Always draw the same numbers per sample, so a change of one parameter does not shift the
  // others' sequences.
  const double r_state = u(rng_), r_loss = u(rng_), r_jitter = u(rng_);
  const double r_normal = std::normal_distribution<double>(0.0, 1.0)(rng_);
  if (f_.bursty()) {
    bad_ = bad_ ? !(r_state < f_.burst_exit) : (r_state < f_.burst_enter);
    d.drop = r_loss < (bad_ ? f_.loss_bad : f_.loss_good);
  } else {
    d.drop = r_loss < f_.loss;
  }
  const double j = f_.jitter == LinkFault::Jitter::Uniform ? r_jitter * f_.jitter_s
                                                           : std::fabs(r_normal) * f_.jitter_s;
  d.delay_s = f_.delay_s + j;
  d.reorder_s = (f_.jitter == LinkFault::Jitter::Uniform ? 1.0 : 3.0) * f_.jitter_s;
  return d;
}

std::uint64_t link_seed(std::uint64_t seed, const std::string& topic, const std::string& reader,
                        int vehicle) {
  std::uint64_t h = 1469598103934665603ULL ^ seed;  // FNV-1a
  const auto mix = [&](unsigned char c) { h = (h ^ c) * 1099511628211ULL; };
  for (char c : topic) mix(static_cast<unsigned char>(c));
  mix(0);
  for (char c : reader) mix(static_cast<unsigned char>(c));
  mix(0);
  for (int i = 0; i < 4; ++i)
    mix(static_cast<unsigned char>((static_cast<unsigned>(vehicle) >> (8 * i)) & 0xff));
  return h;
}

void FaultInjector::set_rules(const std::vector<FaultRule>& rules, std::uint64_t seed) {
  std::vector<FaultRule> mine;
  for (const FaultRule& r : rules)
    if (r.reader.empty() || r.reader == reader_) mine.push_back(r);
  // Links keep their decision state only if their rule and the seed are unchanged.
  std::vector<std::pair<std::pair<std::string, int>, Link>> kept;
  for (auto& l : links_) {
    const LinkFault* now = find_rule(mine, l.first.first, l.first.second);
    if (now && seed == seed_ && *now == l.second.fault) kept.push_back(std::move(l));
  }
  links_.swap(kept);
  rules_.swap(mine);
  seed_ = seed;
}

const LinkFault* FaultInjector::find_rule(const std::vector<FaultRule>& rules,
                                          const std::string& topic, int vehicle) {
  const LinkFault* all = nullptr;
  for (const FaultRule& r : rules) {
    if (r.topic != topic) continue;
    if (r.vehicle == vehicle) return &r.fault;
    if (r.vehicle < 0) all = &r.fault;
  }
  return all;
}

FaultDecision FaultInjector::decide(const std::string& topic, int vehicle) {
  if (rules_.empty()) return {};
  const LinkFault* f = rule(topic, vehicle);
  if (!f) return {};
  for (auto& l : links_)
    if (l.first.first == topic && l.first.second == vehicle) {
      const FaultDecision d = l.second.state.next();
      dropped_ += d.drop;
      delayed_ += !d.drop && d.delay_s > 0.0;
      return d;
    }
  links_.push_back(
      {{topic, vehicle}, Link{*f, LinkFaultState(*f, link_seed(seed_, topic, reader_, vehicle))}});
  const FaultDecision d = links_.back().second.state.next();
  dropped_ += d.drop;
  delayed_ += !d.drop && d.delay_s > 0.0;
  return d;
}

double injected_delay_bound_s(const std::vector<FaultRule>& rules, const std::string& topic,
                              const std::string& reader, int vehicle) {
  std::vector<FaultRule> read_there;
  for (const FaultRule& r : rules)
    if (r.reader.empty() || r.reader == reader) read_there.push_back(r);
  const LinkFault* f = FaultInjector::find_rule(read_there, topic, vehicle);
  if (!f) return 0.0;
  return f->delay_s + LinkFaultState(*f, 0).next().reorder_s;
}

bool LinkFault::operator==(const LinkFault& o) const {
  return delay_s == o.delay_s && jitter_s == o.jitter_s && jitter == o.jitter && loss == o.loss &&
         burst_enter == o.burst_enter && burst_exit == o.burst_exit && loss_good == o.loss_good &&
         loss_bad == o.loss_bad;
}

}  // namespace quad
