// The recorder's sample assembly (quad/monitor/sample_assembler.h): a step goes out once its four
// parts are in, in step order; lock-step waits for every step, except that a monitor joining
// late starts at the first complete step; real time gives a step up once a newer one is
// complete `window` steps later.
#include <gtest/gtest.h>

#include <algorithm>

#include "quad/monitor/sample_assembler.h"

using quad::SampleAssembler;

namespace {
void add_parts(SampleAssembler& a, long step, bool truth, bool estimate, bool setpoint,
               bool actuator) {
  if (truth) a.add_truth(step, 0.002 * static_cast<double>(step), {});
  if (estimate) a.add_estimate(step, {});
  if (setpoint) a.add_setpoint(step, {}, {});
  if (actuator) a.add_actuator(step, {});
}
void add_all(SampleAssembler& a, long step) { add_parts(a, step, true, true, true, true); }
}  // namespace

TEST(SampleAssembler, AStepGoesOutOnceItsFourPartsAreIn) {
  SampleAssembler a;
  add_parts(a, 0, true, true, true, false);
  EXPECT_TRUE(a.pop_complete().empty());
  EXPECT_EQ(a.waiting_for(), "step 0 lacks actuator");
  a.add_actuator(0, {});
  ASSERT_EQ(a.pop_complete().size(), 1u);
}

TEST(SampleAssembler, LockStepWaitsForAMissingStepOnceRecordingStarted) {
  SampleAssembler a;  // window 0
  add_all(a, 0);
  EXPECT_EQ(a.pop_complete().size(), 1u);
  add_parts(a, 1, true, false, true, true);  // step 1 lacks its estimate
  add_all(a, 2);
  EXPECT_TRUE(a.pop_complete().empty());  // 2 is held back behind 1
  a.add_estimate(1, {});
  EXPECT_EQ(a.pop_complete().size(), 2u);  // 1, then 2
}

TEST(SampleAssembler, ALateMonitorStartsWhereItsFeedsOverlap) {
  // Joined at step ~3 800: the estimate history begins at 3776, the truth history (the plant
  // is a batch ahead) at 3808; steps 3776..3807 never complete, 3808 on do.
  SampleAssembler a;
  for (long k = 3776; k < 3808; ++k) add_parts(a, k, false, true, true, true);
  EXPECT_TRUE(a.pop_complete().empty());  // nothing complete yet: wait
  for (long k = 3808; k < 3840; ++k) add_all(a, k);
  const auto out = a.pop_complete();
  ASSERT_EQ(out.size(), 32u);
  EXPECT_EQ(out.front().step, 3808);
  EXPECT_EQ(a.skipped_at_start(), 32);
  EXPECT_EQ(a.dropped(), 0);
}

TEST(SampleAssembler, RealTimeGivesUpAStepOnceOneAWindowNewerIsComplete) {
  SampleAssembler a(10);
  add_parts(a, 0, true, false, true, true);  // lost its estimate
  for (long k = 1; k < 10; ++k) add_all(a, k);
  EXPECT_TRUE(a.pop_complete().empty());  // 9 is not 10 newer
  add_all(a, 10);
  EXPECT_EQ(a.pop_complete().size(), 10u);  // 0 dropped; 1..10 out
  EXPECT_EQ(a.dropped(), 1);
}

TEST(SampleAssembler, AtTheEndTheCompleteStepsGoOutAndTheIncompleteAreCounted) {
  // A recording read back: step 0 lost its estimate and holds 1..3 back (window 10); at the
  // end 1..3 go out, 0 and 4 (no actuator) are given up, and nothing comes out twice.
  SampleAssembler a(10);
  add_parts(a, 0, true, false, true, true);
  for (long k = 1; k < 4; ++k) add_all(a, k);
  add_parts(a, 4, true, true, true, false);
  EXPECT_TRUE(a.pop_complete().empty());
  const auto out = a.pop_remaining();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out.front().step, 1);
  EXPECT_EQ(out.back().step, 3);
  EXPECT_EQ(a.dropped(), 2);
  EXPECT_EQ(a.pending(), 0);
  add_all(a, 3);  // older than what went out: ignored
  EXPECT_TRUE(a.pop_remaining().empty());
}

TEST(SampleAssembler, RealTimeBoundsWhatAFeedThatStoppedForGoodHoldsPending) {
  // The actuator feed dies at step 100 (no standby) while the other three keep coming: no
  // step completes again, so the window never gives one up; the bound (max_pending 64) does:
  // a step goes once a part came for one 64 newer, so at most 64 stay pending.
  SampleAssembler a(10, 64);
  for (long k = 0; k < 100; ++k) add_all(a, k);
  EXPECT_EQ(a.pop_complete().size(), 100u);
  long most_pending = 0;
  for (long k = 100; k < 1100; ++k) {
    add_parts(a, k, true, true, true, false);
    EXPECT_TRUE(a.pop_complete().empty());
    most_pending = std::max(most_pending, a.pending());
  }
  EXPECT_EQ(most_pending, 64);  // 1036..1099 at the end: 1099 - 64 = 1035 went last
  EXPECT_EQ(a.dropped(), 1100 - 100 - 64);
  EXPECT_EQ(a.oldest_pending(), 1036);
  // The feed back (a restarted controller): recording goes on where the bound left it.
  add_all(a, 1100);
  for (long k = 1036; k < 1100; ++k) a.add_actuator(k, {});
  EXPECT_EQ(a.pop_complete().size(), 65u);
}
