// The recorder role (quad/monitor/recorder_service.h): whole steps out in order, the lock-step
// progress it reports to the plant, and real-time steps given up.
#include <gtest/gtest.h>

#include <utility>

#include "quad/monitor/recorder_service.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;
using quad::monitor::RecorderService;

namespace {

struct Harness {
  Harness(const RoleSetup& s, long window, long every)
      : service(s, window, every,
                {[this](unsigned id, const VehicleSample& v) { recorded.emplace_back(id, v.step); },
                 [this](unsigned id, long step) { progress.emplace_back(id, step); }}) {}
  std::vector<std::pair<unsigned, long>> recorded, progress;
  RecorderService service;
};

// All four parts of step k of vehicle `id`; `skip` leaves one out (0 truth .. 3 actuator).
void feed(RecorderService& r, unsigned id, long k, int skip = -1) {
  const Stamp s{id, k, 0.001 * static_cast<double>(k)};
  if (skip != 0) r.on_truth({s, RigidBodyState{}, {}});
  if (skip != 1) r.on_estimate({s, ObserverOutput{}});
  if (skip != 2) r.on_setpoint({s, PositionOutput{}, TrajectorySample{}});
  if (skip != 3) r.on_actuator({s, 9.8, AttitudeOutput{}, 10});
}

}  // namespace

TEST(RecorderService, LockstepReportsNothingYetThenEveryNStepsAndTheLastOne) {
  Harness h(paper_setup(Mode::Lockstep, 1, 9), 0, 4);
  h.service.start();
  ASSERT_EQ(h.progress.size(), 1u);
  EXPECT_EQ(h.progress[0], std::make_pair(0u, -1L));
  for (long k = 0; k <= 9; ++k) {
    feed(h.service, 0, k);
    h.service.poll();
  }
  // -1, then 3 (3 - -1 >= 4), 7, and the last step 9.
  const std::vector<std::pair<unsigned, long>> want{{0, -1}, {0, 3}, {0, 7}, {0, 9}};
  EXPECT_EQ(h.progress, want);
  EXPECT_TRUE(h.service.done());
  EXPECT_EQ(h.recorded.size(), 10u);
}

TEST(RecorderService, AStepGoesOutOnlyWholeAndInStepOrder) {
  Harness h(paper_setup(Mode::Lockstep, 2, 5), 0, 32);
  feed(h.service, 1, 0);
  feed(h.service, 1, 2);     // step 2 before step 1: held
  feed(h.service, 1, 1, 3);  // step 1 lacks its actuator
  h.service.poll();
  std::vector<std::pair<unsigned, long>> want{{1, 0}};
  EXPECT_EQ(h.recorded, want);
  h.service.on_actuator({{1, 1, 0.001}, 9.8, AttitudeOutput{}, 10});
  h.service.poll();
  want = {{1, 0}, {1, 1}, {1, 2}};
  EXPECT_EQ(h.recorded, want);
  EXPECT_FALSE(h.service.done());
  EXPECT_EQ(h.service.vehicles_done(), 0u);
}

TEST(RecorderService, LockstepJoinedLateStartsAtTheFirstWholeStep) {
  Harness h(paper_setup(Mode::Lockstep, 1, 5), 0, 32);
  feed(h.service, 0, 3, 0);  // its truth had left the writer's history
  feed(h.service, 0, 4);
  h.service.poll();
  const std::vector<std::pair<unsigned, long>> want{{0, 4}};
  EXPECT_EQ(h.recorded, want);
  EXPECT_EQ(h.service.vehicles().at(0).assembler.skipped_at_start(), 1);
  EXPECT_EQ(h.service.vehicles().at(0).first_written, 4);
}

TEST(RecorderService, RealtimeGivesUpAStepOnceOneAWindowNewerIsComplete) {
  Harness h(paper_setup(Mode::Realtime, 1, 100), 3, 32);
  h.service.start();
  EXPECT_TRUE(h.progress.empty());  // no flow control in real time
  feed(h.service, 0, 0);
  feed(h.service, 0, 1, 1);  // step 1's estimate lost
  feed(h.service, 0, 2);
  feed(h.service, 0, 3);
  h.service.poll();
  EXPECT_EQ(h.service.dropped(), 0);  // 3 - 1 < 3: step 1 may still come
  feed(h.service, 0, 4);
  h.service.poll();
  EXPECT_EQ(h.service.dropped(), 1);
  ASSERT_EQ(h.recorded.size(), 4u);  // 0, 2, 3, 4
  EXPECT_EQ(h.recorded[1].second, 2);
}

TEST(RecorderService, IgnoresVehiclesOutsideTheScenario) {
  Harness h(paper_setup(Mode::Lockstep, 1, 5), 0, 32);
  feed(h.service, 9, 0);
  h.service.poll();
  EXPECT_TRUE(h.recorded.empty());
  EXPECT_FALSE(h.service.started());
}

TEST(RecorderService, LockstepAFeedThatHoldsAStepWhileNewerStepsComeIsReportedAfterItsTime) {
  Harness h(paper_setup(Mode::Lockstep, 1, 100), 0, 4);
  h.service.start();
  const std::int64_t s = 1'000'000'000;  // 1 s [ns]
  feed(h.service, 0, 0);
  feed(h.service, 0, 1, 0);  // step 1 without its truth
  h.service.poll();
  // Nothing newer behind step 1 yet: a step merely on its way is no stall.
  EXPECT_EQ(h.service.stalled_feeds(0, s), 0u);
  EXPECT_EQ(h.service.stalled_feeds(5 * s, s), 0u);
  feed(h.service, 0, 2);  // step 2 whole: the other feeds flow, truth holds step 1
  h.service.poll();
  EXPECT_EQ(h.service.stalled_feeds(6 * s, s), 0u);  // the watch starts
  EXPECT_EQ(h.service.stalled_feeds(6 * s + s / 2, s), 0u);
  EXPECT_EQ(h.service.stalled_feeds(7 * s, s), SampleAssembler::kTruth);  // 1 s later
  EXPECT_EQ(h.service.stalled_feeds(7 * s + s / 2, s), 0u);               // not again at once
  EXPECT_EQ(h.service.stalled_feeds(8 * s, s), SampleAssembler::kTruth);
  // The truth comes (a renewed reader replays the history): steps 1 and 2 go out, no stall.
  feed(h.service, 0, 1);
  h.service.poll();
  EXPECT_EQ(h.service.stalled_feeds(20 * s, s), 0u);
  EXPECT_EQ(h.recorded.back(), std::make_pair(0u, 2L));
}

TEST(RecorderService, RealtimeNeverReportsAStalledFeed) {
  Harness h(paper_setup(Mode::Realtime, 1, 100), 10, 4);
  feed(h.service, 0, 0, 1);
  feed(h.service, 0, 1);
  h.service.poll();
  EXPECT_EQ(h.service.stalled_feeds(0, 1), 0u);
  EXPECT_EQ(h.service.stalled_feeds(100, 1), 0u);
}
