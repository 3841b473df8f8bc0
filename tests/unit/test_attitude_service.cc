// The attitude-controller role (quad/roles/attitude_service.h): when it commands, the
// stale-input rule, the step after a gap, and the commands it never sends; checked against
// the attitude law (the paper's AttitudeController, or the one the scenario chose) called
// directly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "quad/attitude_controller/geometric_attitude.h"
#include "quad/roles/attitude_service.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;

namespace {

struct Harness {
  explicit Harness(const RoleSetup& s)
      : setup(s),
        service(s, 10,
                {[this](const ActuatorSample& a, bool fresh) {
                   (fresh ? commands : repeats).push_back(a);
                 },
                 log.sink()}) {}
  RoleSetup setup;
  std::vector<ActuatorSample> commands, repeats;
  EventLog log;
  AttitudeService service;
};

MeasurementSample meas(long k, double dt) {
  MeasurementSample m;
  m.stamp = {0, k, dt * static_cast<double>(k)};
  m.x.Q_WB = Quat{0.99, Vec3(0.1, 0.0, 0.05)}.normalized();
  m.x.w_B = Vec3(0.1, -0.2, 0.0);
  return m;
}

SetpointSample sp(long k, double dt, double thrust = 9.8) {
  SetpointSample s;
  s.stamp = {0, k, dt * static_cast<double>(k)};
  s.setpoint.thrust = thrust;
  s.setpoint.w_d_B = Vec3(0.0, 0.0, 0.3);
  return s;
}

AttitudeOutput reference_step(const VehicleConfig& c, const MeasurementSample& m,
                              const SetpointSample& s, double dt) {
  AttitudeController ref(c.attitude, c.attitude_initial);
  return ref.update({m.x.Q_WB, m.x.w_B, s.setpoint.Q_d, s.setpoint.w_d_B, s.setpoint.w_d_dot_B},
                    dt);
}

}  // namespace

TEST(AttitudeService, LockstepCommandsOnceBothInputsOfTheStepAreInInEitherOrder) {
  for (const bool setpoint_first : {false, true}) {
    Harness h(paper_setup(Mode::Lockstep));
    if (setpoint_first) {
      h.service.on_setpoint(sp(0, 0.001), 0);
      EXPECT_TRUE(h.commands.empty());
      h.service.on_measurement(meas(0, 0.001), 0);
    } else {
      h.service.on_measurement(meas(0, 0.001), 0);
      EXPECT_TRUE(h.commands.empty());
      h.service.on_setpoint(sp(0, 0.001), 0);
    }
    ASSERT_EQ(h.commands.size(), 1u);
    const AttitudeOutput ref =
        reference_step(h.setup.vehicles[0], meas(0, 0.001), sp(0, 0.001), 0.001);
    EXPECT_EQ(h.commands[0].output.tau_B, ref.tau_B);
    EXPECT_EQ(h.commands[0].thrust, 9.8);
    EXPECT_EQ(h.commands[0].strength, 10u);
    EXPECT_EQ(h.commands[0].stamp.step, 0);
  }
}

TEST(AttitudeService, LockstepRefusesAnInputAheadOfTheStepExpected) {
  Harness h(paper_setup(Mode::Lockstep));
  EXPECT_THROW(h.service.on_setpoint(sp(1, 0.001), 0), std::runtime_error);
  EXPECT_THROW(h.service.on_measurement(meas(1, 0.001), 0), std::runtime_error);
}

TEST(AttitudeService, RealtimeStaleInputMeansNoCommandUntilBothAreFresh) {
  Harness h(paper_setup(Mode::Realtime));  // deadline 6 ms
  h.service.on_measurement(meas(0, 0.002), 0);
  h.service.on_setpoint(sp(0, 0.002), 0);
  ASSERT_EQ(h.commands.size(), 1u);
  // The measurement link goes silent; setpoints keep coming. 6 ms is not yet stale (> a
  // deadline is); 8 ms and 10 ms are.
  h.service.on_setpoint(sp(3, 0.002), 6 * kMs);
  EXPECT_EQ(h.commands.size(), 2u);
  h.service.on_setpoint(sp(4, 0.002), 8 * kMs);
  h.service.on_setpoint(sp(5, 0.002), 10 * kMs);
  EXPECT_EQ(h.commands.size(), 2u);
  EXPECT_TRUE(h.service.stale(0));
  EXPECT_EQ(h.service.stale_skipped(), 2);
  // Fresh again: the measurement computes the setpoint of step 5 still waiting, then the
  // next setpoint commands as usual.
  h.service.on_measurement(meas(6, 0.002), 11 * kMs);
  ASSERT_EQ(h.commands.size(), 3u);
  EXPECT_EQ(h.commands[2].stamp.step, 5);
  EXPECT_FALSE(h.service.stale(0));
  h.service.on_setpoint(sp(6, 0.002), 12 * kMs);
  EXPECT_EQ(h.commands.size(), 4u);
  EXPECT_EQ(h.log.count(Event::Level::Warn), 2u);  // stale, then fresh again
}

TEST(AttitudeService, RealtimeStepAfterAGapIsAtMostADeadline) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_measurement(meas(0, 0.002), 0);
  h.service.on_setpoint(sp(0, 0.002), 0);
  // Steps 1 and 2 lost on both links: measurement 3 computes step 3 with the newest setpoint,
  // over 3 steps: dt = 6 ms, which is also the most a gap counts (one deadline).
  h.service.on_measurement(meas(3, 0.002), 6 * kMs);
  ASSERT_EQ(h.commands.size(), 2u);
  EXPECT_EQ(h.commands[1].stamp.step, 3);
  EXPECT_DOUBLE_EQ(control_step(h.setup, 3, 0), 0.006);
  EXPECT_DOUBLE_EQ(control_step(h.setup, 2, 0), 0.004);
  EXPECT_DOUBLE_EQ(control_step(h.setup, 50, 0), 0.006);  // 100 ms of steps: one deadline

  AttitudeController ref(h.setup.vehicles[0].attitude, h.setup.vehicles[0].attitude_initial);
  const auto in = [](const MeasurementSample& m, const SetpointSample& s) {
    return AttitudeInput{m.x.Q_WB, m.x.w_B, s.setpoint.Q_d, s.setpoint.w_d_B, s.setpoint.w_d_dot_B};
  };
  ref.update(in(meas(0, 0.002), sp(0, 0.002)), 0.002);
  const AttitudeOutput second = ref.update(in(meas(3, 0.002), sp(0, 0.002)), 0.006);
  EXPECT_EQ(h.commands[1].output.tau_B, second.tau_B);
  EXPECT_EQ(h.commands[1].output.theta_hat, second.theta_hat);
}

TEST(AttitudeService, RealtimeEachStepIsComputedOnItsMeasurementWithTheNewestSetpoint) {
  Harness h(paper_setup(Mode::Realtime));
  const auto in = [](const MeasurementSample& m, const SetpointSample& s) {
    return AttitudeInput{m.x.Q_WB, m.x.w_B, s.setpoint.Q_d, s.setpoint.w_d_B, s.setpoint.w_d_dot_B};
  };
  AttitudeController ref(h.setup.vehicles[0].attitude, h.setup.vehicles[0].attitude_initial);
  // Step 0: the measurement first, then its setpoint (the loop closing): computed on the
  // setpoint.
  h.service.on_measurement(meas(0, 0.002), 0);
  EXPECT_TRUE(h.commands.empty());
  h.service.on_setpoint(sp(0, 0.002), 0);
  ASSERT_EQ(h.commands.size(), 1u);
  ref.update(in(meas(0, 0.002), sp(0, 0.002)), 0.002);
  // Step 1 on its measurement, with setpoint 0; setpoint 1 comes after, kept for step 2.
  h.service.on_measurement(meas(1, 0.002), 2 * kMs);
  ASSERT_EQ(h.commands.size(), 2u);
  EXPECT_EQ(h.commands[1].stamp.step, 1);
  EXPECT_EQ(h.commands[1].thrust, 9.8);
  EXPECT_EQ(h.commands[1].output.tau_B, ref.update(in(meas(1, 0.002), sp(0, 0.002)), 0.002).tau_B);
  h.service.on_setpoint(sp(1, 0.002, 9.5), 2 * kMs + 300000);
  EXPECT_EQ(h.commands.size(), 2u);  // step 1 is done: no command, no repeat
  EXPECT_TRUE(h.repeats.empty());
  h.service.on_measurement(meas(2, 0.002), 4 * kMs);
  ASSERT_EQ(h.commands.size(), 3u);
  EXPECT_EQ(h.commands[2].thrust, 9.5);     // setpoint 1's
  EXPECT_EQ(h.service.held_setpoint(), 0);  // each step had the previous step's setpoint
  // Setpoint 2 lost: step 3 flies with setpoint 1, counted.
  h.service.on_measurement(meas(3, 0.002), 6 * kMs);
  ASSERT_EQ(h.commands.size(), 4u);
  EXPECT_EQ(h.commands[3].thrust, 9.5);
  EXPECT_EQ(h.service.held_setpoint(), 1);
  EXPECT_EQ(h.service.vehicle_status().at(0).held_setpoint, 1);
  // Measurement 4 lost: its setpoint computes step 4, with measurement 3.
  h.service.on_setpoint(sp(3, 0.002, 9.0), 6 * kMs + 300000);
  h.service.on_setpoint(sp(4, 0.002, 8.5), 8 * kMs + 300000);
  ASSERT_EQ(h.commands.size(), 5u);
  EXPECT_EQ(h.commands[4].stamp.step, 4);
  EXPECT_EQ(h.commands[4].thrust, 8.5);
}

TEST(AttitudeService, LockstepNeverComputesWithoutTheStepsOwnSetpoint) {
  Harness h(paper_setup(Mode::Lockstep));
  h.service.on_measurement(meas(0, 0.001), 0);
  h.service.on_setpoint(sp(0, 0.001), 0);
  h.service.on_measurement(meas(1, 0.001), 0);
  EXPECT_EQ(h.commands.size(), 1u);
  EXPECT_EQ(h.service.held_setpoint(), 0);
}

TEST(AttitudeService, RealtimeAnswersARepeatedSetpointWithTheSameCommand) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_measurement(meas(0, 0.002), 0);
  h.service.on_setpoint(sp(0, 0.002), 0);
  h.service.on_setpoint(sp(0, 0.002), 2 * kMs);
  ASSERT_EQ(h.repeats.size(), 1u);
  EXPECT_EQ(h.repeats[0].output.tau_B, h.commands[0].output.tau_B);
}

TEST(AttitudeService, NeverSendsANonFiniteCommandAndSaysSoOnce) {
  Harness h(paper_setup(Mode::Lockstep));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (long k = 0; k < 3; ++k) {
    h.service.on_measurement(meas(k, 0.001), 0);
    h.service.on_setpoint(sp(k, 0.001, nan), 0);
  }
  EXPECT_TRUE(h.commands.empty());
  EXPECT_EQ(h.log.count(Event::Level::Error), 1u);
}

TEST(AttitudeService, AVehicleFliesTheAttitudeLawItsScenarioChose) {
  RoleSetup s = paper_setup(Mode::Lockstep);
  s.vehicles[0].attitude_law = {"geometric", {{{"k_R", {1.0, 1.0, 0.5}}}}};
  Harness h(s);
  h.service.on_measurement(meas(0, 0.001), 0);
  h.service.on_setpoint(sp(0, 0.001), 0);
  ASSERT_EQ(h.commands.size(), 1u);
  GeometricAttitudeParams p;
  p.k_R = Vec3(1.0, 1.0, 0.5).asDiagonal();
  const MeasurementSample m = meas(0, 0.001);
  const SetpointSample c = sp(0, 0.001);
  const AttitudeOutput ref = GeometricAttitude(p).update(
      {m.x.Q_WB, m.x.w_B, c.setpoint.Q_d, c.setpoint.w_d_B, c.setpoint.w_d_dot_B}, 0.001);
  EXPECT_EQ(h.commands[0].output.tau_B, ref.tau_B);
  // Not the paper's law: its torque for the same inputs differs.
  EXPECT_NE(reference_step(paper_setup(Mode::Lockstep).vehicles[0], m, c, 0.001).tau_B, ref.tau_B);
}
