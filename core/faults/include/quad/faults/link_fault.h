// Fault injection on one link (a topic, at its readers, for one vehicle or all): latency (a
// fixed part plus jitter, uniform on [0, jitter] or |normal(0, jitter)|) and loss (independent
// with probability p, or bursty: a Gilbert-Elliott chain with a good and a bad state). Seeded:
// the same seed gives the same decision for the n-th sample of a link, whatever the timing.
// Pure: std only.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace quad {

struct LinkFault {
  enum class Jitter { Uniform, Normal };
  double delay_s = 0.0;   // fixed latency added [s], >= 0
  double jitter_s = 0.0;  // random latency added on top [s], >= 0
  Jitter jitter = Jitter::Uniform;
  double loss = 0.0;  // independent loss probability, in [0, 1]
  // Bursty loss (Gilbert-Elliott), used when burst_enter > 0: per sample, good -> bad with
  // probability burst_enter and bad -> good with burst_exit; a sample is lost with
  // probability loss_good in the good state (0) and loss_bad in the bad one (1).
  double burst_enter = 0.0, burst_exit = 1.0, loss_good = 0.0, loss_bad = 1.0;

  bool bursty() const { return burst_enter > 0.0; }
  bool any() const { return delay_s > 0.0 || jitter_s > 0.0 || loss > 0.0 || bursty(); }
  // Long-run fraction of samples lost.
  double mean_loss() const;
  // "" when valid, else what is wrong ("loss must be in [0, 1]").
  std::string invalid() const;
  // "delay 20 ms + uniform jitter 5 ms, loss 10 %" (or "none").
  std::string describe() const;
  // Every field equal.
  bool operator==(const LinkFault& o) const;
  bool operator!=(const LinkFault& o) const { return !(*this == o); }
};

// A rule: `fault` on `topic` as read by `reader` (a role: "observer", ...; "" every reader),
// for `vehicle` (-1: every vehicle). A rule for one vehicle overrides one for all.
struct FaultRule {
  std::string topic;
  std::string reader;
  int vehicle = -1;
  LinkFault fault;
};

// Whether `reader` (a role; "" any) reads `topic`: the loop's links a fault can be put on
// (measurement -> observer, attitude; estimate -> position; attitude_setpoint -> attitude;
// actuator -> plant, observer).
bool fault_topic_read_by(const std::string& topic, const std::string& reader);
// "" when `r` may be injected into a run in that mode, else why not. `vehicle_known` tells
// whether r.vehicle (>= 0) is one of the run's.
std::string fault_rule_invalid(const FaultRule& r, bool lockstep, bool vehicle_known);

// The most delay the rule in force (as FaultInjector chooses it) puts on a sample of `topic`
// read by `reader` for `vehicle`: its fixed delay plus its jitter's bound (uniform: jitter_s;
// normal: 3 jitter_s, beyond which 0.3 % of the samples fall) [s]; 0 without a rule.
double injected_delay_bound_s(const std::vector<FaultRule>& rules, const std::string& topic,
                              const std::string& reader, int vehicle);

// What happens to one sample.
struct FaultDecision {
  bool drop = false;
  double delay_s = 0.0;
  // The rule's jitter bound (uniform: jitter_s; normal: 3 jitter_s) [s]: how far its own
  // samples may overtake each other. A sample is never let overtake one held longer by an
  // earlier rule (a delay cleared or lowered): the link keeps its order, as DDS delivers it.
  double reorder_s = 0.0;
};

// The decisions for one link's samples, in order.
class LinkFaultState {
 public:
  LinkFaultState(const LinkFault& f, std::uint64_t seed) : f_(f), rng_(seed) {}
  FaultDecision next();

 private:
  LinkFault f_;
  std::mt19937_64 rng_;
  bool bad_ = false;
};

// The seed of a link: the run's seed mixed with the topic, the reader and the vehicle.
std::uint64_t link_seed(std::uint64_t seed, const std::string& topic, const std::string& reader,
                        int vehicle);

// One process's faults: the rules in force and a decision state per (topic, vehicle) link.
class FaultInjector {
 public:
  // `reader`: this process's role, for rules naming one.
  explicit FaultInjector(std::string reader = "") : reader_(std::move(reader)) {}
  // Replaces the rules; links whose rule changed start a new decision sequence.
  void set_rules(const std::vector<FaultRule>& rules, std::uint64_t seed);
  // The rule in force for `topic` and `vehicle` here (nullptr: none).
  const LinkFault* rule(const std::string& topic, int vehicle) const {
    return find_rule(rules_, topic, vehicle);
  }
  static const LinkFault* find_rule(const std::vector<FaultRule>& rules, const std::string& topic,
                                    int vehicle);
  FaultDecision decide(const std::string& topic, int vehicle);
  bool any() const { return !rules_.empty(); }
  long dropped() const { return dropped_; }
  long delayed() const { return delayed_; }

 private:
  std::string reader_;
  std::uint64_t seed_ = 0;
  std::vector<FaultRule> rules_;  // only those for this reader
  struct Link {
    LinkFault fault;
    LinkFaultState state;
  };
  std::vector<std::pair<std::pair<std::string, int>, Link>> links_;
  long dropped_ = 0, delayed_ = 0;
};

}  // namespace quad
