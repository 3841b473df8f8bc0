// InputGuard (quad/inputs/input_guard.h): which loop samples a reader refuses, and how the step
// anchor follows a real jump but not a single corrupt step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quad/inputs/input_guard.h"

namespace quad {
namespace {

const SampleContent kGood{};

// Real time at 500 Hz control: 1 s of steps either way, 3 agreeing refusals to move.
InputGuardParams realtime() {
  InputGuardParams p;
  p.max_lag_steps = 500;
  p.max_lead_steps = 500;
  p.resync_after = 3;
  return p;
}

TEST(InputGuard, TakesASteadyStreamAndItsRepeatsAndSmallReorderings) {
  InputGuard g(realtime(), {0, 1});
  for (unsigned long long k = 0; k < 100; ++k) ASSERT_TRUE(g.accept(0, k, kGood));
  EXPECT_TRUE(g.accept(0, 99, kGood));  // the plant repeats a step (step 0 until the loop closes)
  EXPECT_TRUE(g.accept(0, 97, kGood));  // reordered by two: late, not a replay
  EXPECT_EQ(g.anchor(0), 99);           // an older step does not move the anchor back
  EXPECT_EQ(g.rejected(0).total(), 0);
}

TEST(InputGuard, RefusesBadNumberNumbersAndAFarFromUnitQuaternion) {
  InputGuard g(realtime());
  SampleContent nan;
  nan.finite = false;
  Rejection why{};
  EXPECT_FALSE(g.accept(0, 0, nan, &why));
  EXPECT_EQ(why, Rejection::BadNumber);
  SampleContent q;
  q.has_quaternion = true;
  q.quaternion_norm = 1.0 + 2e-3;  // tolerance 1e-3
  EXPECT_FALSE(g.accept(0, 0, q, &why));
  EXPECT_EQ(why, Rejection::QuaternionNorm);
  q.quaternion_norm = std::numeric_limits<double>::quiet_NaN();  // NaN compares false: refused
  EXPECT_FALSE(g.accept(0, 0, q, &why));
  q.quaternion_norm = 1.0 - 5e-4;
  EXPECT_TRUE(g.accept(0, 0, q));
  EXPECT_EQ(g.rejected(0)[Rejection::BadNumber], 1);
  EXPECT_EQ(g.rejected(0)[Rejection::QuaternionNorm], 2);
  EXPECT_EQ(g.rejected(0).describe(), "bad number 1, quaternion norm 2");
}

TEST(InputGuard, RefusesAVehicleTheScenarioDoesNotHave) {
  InputGuard g(realtime(), {0, 1, 2});
  Rejection why{};
  EXPECT_FALSE(g.accept(7, 10, kGood, &why));
  EXPECT_EQ(why, Rejection::UnknownVehicle);
  EXPECT_EQ(g.rejected(7)[Rejection::UnknownVehicle], 1);
  EXPECT_TRUE(InputGuard(realtime()).accept(7, 10, kGood));  // no list: any id
}

TEST(InputGuard, OneCorruptStepAheadOrBehindIsRefusedAndTheFlightGoesOn) {
  InputGuard g(realtime());
  for (unsigned long long k = 1000; k <= 1010; ++k) ASSERT_TRUE(g.accept(0, k, kGood));
  Rejection why{};
  EXPECT_FALSE(g.accept(0, 1010 + 501, kGood, &why));  // 501 ahead > 500
  EXPECT_EQ(why, Rejection::FutureStep);
  EXPECT_FALSE(g.accept(0, 1010 - 501, kGood, &why));  // 501 behind > 500
  EXPECT_EQ(why, Rejection::PastStep);
  EXPECT_FALSE(g.accept(0, ~0ull, kGood, &why));  // 2^64 - 1: no overflow, a future step
  EXPECT_EQ(why, Rejection::FutureStep);
  EXPECT_TRUE(g.accept(0, 1011, kGood));  // the next good one: taken, anchor unchanged
  EXPECT_EQ(g.anchor(0), 1011);
  EXPECT_TRUE(g.accept(0, 1011 + 500, kGood));  // exactly the lead: taken
  EXPECT_EQ(g.rejected(0).describe(), "past step 1, future step 2");
}

TEST(InputGuard, AWriterBackFromAFreezeIsFollowedAfterThreeAgreeingSteps) {
  // A controller frozen 1.6 s at 500 Hz comes back 800 steps ahead: refused three times,
  // then the fourth agreeing step is taken and the anchor follows.
  InputGuard g(realtime());
  ASSERT_TRUE(g.accept(0, 100, kGood));
  EXPECT_FALSE(g.accept(0, 900, kGood));
  EXPECT_FALSE(g.accept(0, 901, kGood));
  EXPECT_FALSE(g.accept(0, 902, kGood));
  EXPECT_TRUE(g.accept(0, 903, kGood));
  EXPECT_EQ(g.anchor(0), 903);
  EXPECT_EQ(g.resyncs(), 1);
  EXPECT_EQ(g.rejected(0)[Rejection::FutureStep], 3);
  EXPECT_TRUE(g.accept(0, 904, kGood));
}

TEST(InputGuard, CorruptStepsThatDoNotAgreeNeverMoveTheAnchor) {
  InputGuard g(realtime());
  ASSERT_TRUE(g.accept(0, 100, kGood));
  // Far and scattered (each more than the lead from the one before, or going back).
  for (unsigned long long k : {5000ull, 90000ull, 2000ull, 700000ull, 650000ull, 3000000ull})
    EXPECT_FALSE(g.accept(0, k, kGood)) << k;
  EXPECT_EQ(g.anchor(0), 100);
  EXPECT_EQ(g.resyncs(), 0);
  // A good sample between refused ones breaks their run as well.
  EXPECT_FALSE(g.accept(0, 5000, kGood));
  EXPECT_FALSE(g.accept(0, 5001, kGood));
  EXPECT_TRUE(g.accept(0, 101, kGood));
  EXPECT_FALSE(g.accept(0, 5002, kGood));
  EXPECT_FALSE(g.accept(0, 5003, kGood));
  EXPECT_EQ(g.anchor(0), 101);
}

TEST(InputGuard, LockStepNeverMovesTheAnchorAndAllowsOneStepEitherWay) {
  InputGuardParams p;
  p.max_lag_steps = 1;
  p.max_lead_steps = 1;
  p.resync_after = 0;
  InputGuard g(p);
  ASSERT_TRUE(g.accept(0, 10, kGood));
  ASSERT_TRUE(g.accept(0, 11, kGood));
  EXPECT_TRUE(g.accept(0, 10, kGood));  // the step before (a resend)
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(g.accept(0, 13 + i, kGood));
  EXPECT_EQ(g.anchor(0), 11);
  EXPECT_FALSE(g.accept(0, 9, kGood));
}

TEST(InputGuard, ParametersAreChecked) {
  EXPECT_EQ(realtime().check(), "");
  InputGuardParams p;
  p.max_lead_steps = 0;
  EXPECT_EQ(p.check(), "max_lead_steps must be >= 1");
  p = {};
  p.quaternion_tolerance = 0.0;
  EXPECT_EQ(p.check(), "quaternion_tolerance must be in (0, 1)");
}

}  // namespace
}  // namespace quad
