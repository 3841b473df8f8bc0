// The position-controller role (quad/roles/position_service.h): missions, the estimate held
// until its mission comes, the order of steps; checked against the PositionController
// library and the trajectory evaluated directly.
#include <gtest/gtest.h>

#include <stdexcept>

#include "quad/roles/position_service.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;

namespace {

struct Harness {
  explicit Harness(const RoleSetup& s)
      : setup(s),
        service(s, {[this](const SetpointSample& sp, bool fresh) {
                      (fresh ? setpoints : repeats).push_back(sp);
                    },
                    log.sink()}) {}
  RoleSetup setup;
  std::vector<SetpointSample> setpoints, repeats;
  EventLog log;
  PositionService service;
};

EstimateSample est(long k, double dt, unsigned id = 0) {
  EstimateSample e;
  e.stamp = {id, k, dt * static_cast<double>(k)};
  e.estimate.p_hat_W = Vec3(0.1, 0.0, 0.9);
  e.estimate.v_hat_W = Vec3::Zero();
  e.estimate.p_hat_dot_W = Vec3::Zero();
  e.estimate.v_hat_dot_free_W = Vec3(0, 0, -9.8);
  e.estimate.b3_W = Vec3(0, 0, 1);
  e.estimate.p_tilde_W = Vec3::Zero();
  return e;
}

TrajectorySpec circle() {
  TrajectorySpec t;
  t.kind = TrajectoryKind::Circle;
  t.centre_W = Vec3(0, 0, 1);
  t.radius_x = t.radius_y = 1.0;
  t.period = 10.0;
  return t;
}

}  // namespace

TEST(PositionService, AnEstimateBeforeItsMissionIsHeldAndFlownWhenTheMissionComes) {
  Harness h(paper_setup(Mode::Lockstep, 2));
  EXPECT_EQ(h.service.missing_missions(), "0,1");
  h.service.on_estimate(est(0, 0.001));
  EXPECT_TRUE(h.setpoints.empty());
  h.service.on_mission(0, circle(), 1);
  EXPECT_EQ(h.service.missing_missions(), "1");
  ASSERT_EQ(h.setpoints.size(), 1u);

  PositionController ref(h.setup.vehicles[0].position);
  const TrajectorySample r = evaluate(circle(), 0.0);
  const PositionOutput o = ref.update({est(0, 0.001).estimate, r}, 0.001);
  EXPECT_EQ(h.setpoints[0].setpoint.thrust, o.thrust);
  EXPECT_EQ(h.setpoints[0].setpoint.Q_d.eps, o.Q_d.eps);
  EXPECT_EQ(h.setpoints[0].reference.p_W, r.p_W);
  EXPECT_EQ(h.setpoints[0].stamp.step, 0);
}

TEST(PositionService, ARefusedMissionIsSaidAndLeavesTheVehicleWithoutOne) {
  Harness h(paper_setup(Mode::Lockstep));
  h.service.on_mission(0, std::nullopt, 99);
  EXPECT_EQ(h.service.missing_missions(), "0");
  EXPECT_EQ(h.log.count(Event::Level::Error), 1u);
}

TEST(PositionService, LockstepRefusesAnEstimateAheadOfTheStepExpected) {
  Harness h(paper_setup(Mode::Lockstep));
  h.service.on_mission(0, circle(), 1);
  h.service.on_estimate(est(0, 0.001));
  h.service.on_estimate(est(0, 0.001));  // a replay: ignored
  EXPECT_EQ(h.setpoints.size(), 1u);
  EXPECT_THROW(h.service.on_estimate(est(2, 0.001)), std::runtime_error);
}

TEST(PositionService, RealtimeFliesTheNewestStepAndRepeatsTheLastOne) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_mission(0, circle(), 1);
  h.service.on_estimate(est(0, 0.002));
  h.service.on_estimate(est(0, 0.002));  // step 0 again while the loop closes
  h.service.on_estimate(est(4, 0.002));  // steps 1-3 lost
  ASSERT_EQ(h.setpoints.size(), 2u);
  ASSERT_EQ(h.repeats.size(), 1u);
  EXPECT_EQ(h.repeats[0].setpoint.thrust, h.setpoints[0].setpoint.thrust);
  EXPECT_EQ(h.setpoints[1].stamp.step, 4);
}

TEST(PositionService, IsDoneWhenEveryVehicleFlewItsLastStep) {
  Harness h(paper_setup(Mode::Lockstep, 2, 1));
  h.service.on_mission(0, circle(), 1);
  h.service.on_mission(1, circle(), 1);
  for (long k = 0; k <= 1; ++k) {
    EXPECT_FALSE(h.service.done());
    h.service.on_estimate(est(k, 0.001, 0));
    h.service.on_estimate(est(k, 0.001, 1));
  }
  EXPECT_TRUE(h.service.done());
  EXPECT_EQ(h.service.vehicles_done(), 2u);
}
