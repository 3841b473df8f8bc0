// Fault injection decisions (quad/faults/link_fault.h): loss rates against their definitions,
// Gilbert-Elliott bursts against the chain's stationary law and mean burst length, latency
// bounds, reproducibility from the seed, and which rule applies where.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/faults/link_fault.h"

using quad::FaultDecision;
using quad::FaultInjector;
using quad::FaultRule;
using quad::LinkFault;
using quad::LinkFaultState;

namespace {
constexpr int kN = 200000;  // samples: a binomial rate's standard error is < 0.12 % here
}

TEST(LinkFault, IndependentLossHitsItsProbability) {
  LinkFault f;
  f.loss = 0.1;
  LinkFaultState s(f, 42);
  int lost = 0;
  for (int i = 0; i < kN; ++i) lost += s.next().drop;
  // sd of the rate: sqrt(0.1 * 0.9 / 2e5) = 0.00067; allow 5 sd.
  EXPECT_NEAR(lost / double(kN), 0.1, 0.0034);
}

TEST(LinkFault, BurstsHaveTheChainsMeanLossAndLength) {
  LinkFault f;
  f.burst_enter = 0.02;  // good -> bad
  f.burst_exit = 0.2;    // bad -> good: bursts last 1 / 0.2 = 5 samples on average
  // Stationary P(bad) = 0.02 / (0.02 + 0.2) = 0.0909 = the mean loss (bad loses all).
  EXPECT_NEAR(f.mean_loss(), 0.02 / 0.22, 1e-12);
  LinkFaultState s(f, 7);
  int lost = 0, bursts = 0;
  bool prev = false;
  for (int i = 0; i < kN; ++i) {
    const bool d = s.next().drop;
    lost += d;
    bursts += d && !prev;
    prev = d;
  }
  EXPECT_NEAR(lost / double(kN), f.mean_loss(), 0.01);
  EXPECT_NEAR(lost / double(bursts), 5.0, 0.3);  // mean burst length
}

TEST(LinkFault, LatencyIsTheDelayPlusJitterWithinItsBounds) {
  LinkFault f;
  f.delay_s = 0.020;
  f.jitter_s = 0.005;
  LinkFaultState s(f, 1);
  double lo = 1, hi = 0, sum = 0;
  for (int i = 0; i < kN; ++i) {
    const double d = s.next().delay_s;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    sum += d;
  }
  EXPECT_GE(lo, 0.020);
  EXPECT_LE(hi, 0.025);
  EXPECT_NEAR(sum / kN, 0.0225, 1e-4);   // uniform on [20, 25] ms: mean 22.5 ms
  f.jitter = LinkFault::Jitter::Normal;  // |N(0, 5 ms)|: mean 5 sqrt(2/pi) = 3.99 ms
  LinkFaultState n(f, 1);
  sum = 0;
  for (int i = 0; i < kN; ++i) sum += n.next().delay_s;
  EXPECT_NEAR(sum / kN, 0.020 + 0.005 * std::sqrt(2.0 / 3.14159265358979323846), 1e-4);
}

TEST(LinkFault, TheSameSeedGivesTheSameFaults) {
  LinkFault f;
  f.loss = 0.3;
  f.jitter_s = 0.01;
  LinkFaultState a(f, 99), b(f, 99), c(f, 100);
  int same = 0, differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const FaultDecision x = a.next(), y = b.next(), z = c.next();
    same += x.drop == y.drop && x.delay_s == y.delay_s;
    differ += x.drop != z.drop;
  }
  EXPECT_EQ(same, 1000);
  EXPECT_GT(differ, 100);
}

TEST(LinkFault, InvalidSettingsAreNamed) {
  LinkFault f;
  f.loss = 1.5;
  EXPECT_EQ(f.invalid(), "loss must be in [0, 1]");
  f = LinkFault{};
  f.delay_s = -0.001;
  EXPECT_NE(f.invalid().find("delay"), std::string::npos);
  f = LinkFault{};
  f.burst_enter = 0.1;
  f.burst_exit = 0.0;
  EXPECT_NE(f.invalid().find("burst_exit"), std::string::npos);
  EXPECT_EQ(LinkFault{}.invalid(), "");
}

TEST(FaultInjector, AVehicleRuleOverridesTheFleetRuleAndOtherReadersAreUntouched) {
  FaultRule all{"measurement", "", -1, {}};
  all.fault.delay_s = 0.01;
  FaultRule two{"measurement", "", 2, {}};
  two.fault.delay_s = 0.03;
  FaultRule elsewhere{"measurement", "attitude", -1, {}};
  elsewhere.fault.loss = 1.0;
  FaultInjector obs("observer");
  obs.set_rules({all, two, elsewhere}, 1);
  EXPECT_DOUBLE_EQ(obs.decide("measurement", 0).delay_s, 0.01);
  EXPECT_DOUBLE_EQ(obs.decide("measurement", 2).delay_s, 0.03);
  EXPECT_FALSE(obs.decide("measurement", 0).drop);           // the attitude rule is not ours
  EXPECT_DOUBLE_EQ(obs.decide("actuator", 0).delay_s, 0.0);  // no rule: untouched
  obs.set_rules({}, 1);
  EXPECT_FALSE(obs.any());
  EXPECT_DOUBLE_EQ(obs.decide("measurement", 2).delay_s, 0.0);
}

TEST(FaultInjector, ALinkKeepsItsSequenceUnlessItsRuleOrTheSeedChanges) {
  // Decisions of a 50 % loss link: the same table again continues the sequence; any changed
  // field (here only loss_bad of a bursty rule) or seed restarts it from the seed.
  FaultRule r{"measurement", "", -1, {}};
  r.fault.burst_enter = 0.2;
  r.fault.burst_exit = 0.2;
  r.fault.loss_bad = 0.9;
  const auto first = [](FaultInjector& f, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += f.decide("measurement", 0).drop ? 'x' : '.';
    return s;
  };
  FaultInjector ref;
  ref.set_rules({r}, 7);
  const std::string seq = first(ref, 64);  // the sequence from the seed

  FaultInjector a;
  a.set_rules({r}, 7);
  EXPECT_EQ(first(a, 32), seq.substr(0, 32));
  a.set_rules({r}, 7);  // unchanged: goes on where it was
  EXPECT_EQ(first(a, 32), seq.substr(32, 32));

  FaultRule changed = r;
  changed.fault.loss_bad = 0.8;
  a.set_rules({changed}, 7);
  a.set_rules({r}, 7);  // back to the first rule: a new sequence, from the seed
  EXPECT_EQ(first(a, 32), seq.substr(0, 32));
  EXPECT_TRUE(changed.fault != r.fault);
}

TEST(InjectedDelayBound, IsTheDelayPlusTheJittersBoundOfTheRuleThatApplies) {
  FaultRule all{"actuator", "", -1, {}};
  all.fault.delay_s = 0.010;
  all.fault.jitter_s = 0.002;  // uniform on [0, 2 ms]: at most 12 ms
  FaultRule three{"actuator", "plant", 3, {}};
  three.fault.delay_s = 0.020;
  three.fault.jitter_s = 0.001;
  three.fault.jitter = LinkFault::Jitter::Normal;  // |N(0, 1 ms)|: 3 sigma, 23 ms
  FaultRule observer{"actuator", "observer", -1, {}};
  observer.fault.delay_s = 0.5;
  const std::vector<FaultRule> rules{all, three, observer};
  EXPECT_DOUBLE_EQ(quad::injected_delay_bound_s(rules, "actuator", "plant", 0), 0.012);
  EXPECT_DOUBLE_EQ(quad::injected_delay_bound_s(rules, "actuator", "plant", 3), 0.023);
  // The observer's rule is for its own reading of the link only; no rule on another topic.
  EXPECT_DOUBLE_EQ(quad::injected_delay_bound_s({observer}, "actuator", "plant", 0), 0.0);
  EXPECT_DOUBLE_EQ(quad::injected_delay_bound_s(rules, "measurement", "plant", 0), 0.0);
  // The reordering a rule allows its own samples is its jitter's bound, whatever was drawn.
  EXPECT_DOUBLE_EQ(LinkFaultState(three.fault, 7).next().reorder_s, 0.003);
  EXPECT_DOUBLE_EQ(LinkFaultState(all.fault, 7).next().reorder_s, 0.002);
}
