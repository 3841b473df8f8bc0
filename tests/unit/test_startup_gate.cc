// The start-up gate (quad/roles/startup_gate.h): open once nothing is missing, a note after
// 5 s and every 10 s after, given up past the timeout.
#include <gtest/gtest.h>

#include "quad/roles/startup_gate.h"

using quad::roles::StartupGate;
using V = StartupGate::Verdict;

TEST(StartupGate, OpensOnceNothingIsMissingWhateverTheTime) {
  StartupGate g(60.0);
  EXPECT_EQ(g.check("", 0.0), V::Open);
  EXPECT_EQ(g.check("", 100.0), V::Open);  // nothing missing wins over the timeout
}

TEST(StartupGate, SaysWhatIsMissingAfter5SecondsThenEvery10) {
  StartupGate g(60.0);
  EXPECT_EQ(g.check("actuator 0/1", 0.01), V::Wait);
  EXPECT_EQ(g.check("actuator 0/1", 4.99), V::Wait);
  EXPECT_EQ(g.check("actuator 0/1", 5.0), V::Note);
  EXPECT_EQ(g.check("actuator 0/1", 5.01), V::Wait);
  EXPECT_EQ(g.check("actuator 0/1", 14.9), V::Wait);
  EXPECT_EQ(g.check("actuator 0/1", 15.0), V::Note);
  // A long pause between checks gives one note, not one per period missed.
  EXPECT_EQ(g.check("actuator 0/1", 47.0), V::Note);
  EXPECT_EQ(g.check("actuator 0/1", 50.0), V::Wait);
  EXPECT_EQ(g.check("actuator 0/1", 55.0), V::Note);
}

TEST(StartupGate, GivesUpPastTheTimeout) {
  StartupGate g(10.0);
  EXPECT_EQ(g.check("1/3 processes ready", 6.0), V::Note);
  EXPECT_EQ(g.check("1/3 processes ready", 10.0), V::Wait);  // at the limit: still waits
  EXPECT_EQ(g.check("1/3 processes ready", 10.01), V::GiveUp);
}
