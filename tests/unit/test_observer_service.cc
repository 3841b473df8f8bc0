// The observer role (quad/roles/observer_service.h): the order in which it uses its two
// inputs, the catch-up of missed steps and the failsafe's thrust, checked against the
// Observer library called directly in the loop's order (vehicle_loop.h, steps 2 and 5).
#include <gtest/gtest.h>

#include <stdexcept>

#include "quad/plant/failsafe.h"
#include "quad/roles/observer_service.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;

namespace {

struct Harness {
  explicit Harness(const RoleSetup& s)
      : setup(s),
        service(s, {[this](const EstimateSample& e, bool fresh) {
                      (fresh ? estimates : repeats).push_back(e);
                    },
                    log.sink()}) {}
  RoleSetup setup;
  std::vector<EstimateSample> estimates, repeats;
  EventLog log;
  ObserverService service;
};

// A measurement of step k: the vehicle 1 cm higher each step, tilted a little.
MeasurementSample meas(long k, unsigned id = 0) {
  MeasurementSample m;
  m.stamp = {id, k, 0.001 * static_cast<double>(k)};
  m.x.p_W = Vec3(2.5, 2.5, 0.01 * static_cast<double>(k));
  m.x.Q_WB = Quat{0.9998, Vec3(0.02, 0.0, 0.0)}.normalized();
  return m;
}

ActuatorSample act(long k, double thrust, unsigned id = 0) {
  ActuatorSample a;
  a.stamp = {id, k, 0.001 * static_cast<double>(k)};
  a.thrust = thrust;
  return a;
}

void expect_same(const ObserverState& a, const ObserverState& b) {
  EXPECT_EQ(a.p_hat_W, b.p_hat_W);
  EXPECT_EQ(a.v_hat_W, b.v_hat_W);
}

}  // namespace

TEST(ObserverService, LockstepUsesTheInboxInStepOrderWhateverTheArrivalOrder) {
  Harness h(paper_setup(Mode::Lockstep));
  // measurement 1 arrives before actuator 0 (two writers, two paths).
  h.service.on_measurement(meas(0), 0);
  h.service.on_measurement(meas(1), 0);
  ASSERT_EQ(h.estimates.size(), 1u);  // estimate_1 needs the state advanced by actuator_0
  h.service.on_actuator(act(0, 9.0), 0);
  ASSERT_EQ(h.estimates.size(), 2u);
  h.service.on_actuator(act(1, 11.0), 0);

  // The reference: output(p_0), update(p_0, T_0), output(p_1), update(p_1, T_1).
  const VehicleConfig& c = h.setup.vehicles[0];
  Observer ref(c.observer, c.observer_initial);
  const ObserverOutput e0 = ref.output(meas(0).x.p_W, rotation(meas(0).x.Q_WB));
  ref.update(meas(0).x.p_W, rotation(meas(0).x.Q_WB), 9.0, 0.001);
  const ObserverOutput e1 = ref.output(meas(1).x.p_W, rotation(meas(1).x.Q_WB));
  ref.update(meas(1).x.p_W, rotation(meas(1).x.Q_WB), 11.0, 0.001);

  EXPECT_EQ(h.estimates[0].stamp.step, 0);
  EXPECT_EQ(h.estimates[0].estimate.p_hat_W, e0.p_hat_W);
  EXPECT_EQ(h.estimates[1].stamp.step, 1);
  EXPECT_EQ(h.estimates[1].estimate.v_hat_W, e1.v_hat_W);
  EXPECT_EQ(h.estimates[1].estimate.p_tilde_W, e1.p_tilde_W);
  expect_same(h.service.state(0), ref.state());
}

TEST(ObserverService, AVehiclesVelocitySourceAndPositionPeriodComeFromItsScenario) {
  // A 250 Hz position (every 4 steps of 1 ms): the measurement of step 1 is not fresh, so the
  // service predicts (the sampled form of VelocityEstimator, period 4), as the loop does.
  RoleSetup s = paper_setup(Mode::Lockstep);
  s.vehicles[0].sensors.position.rate_hz = 250.0;
  Harness h(s);
  MeasurementSample m0 = meas(0), m1 = meas(1);
  m0.fresh = kFreshIdeal;
  m1.fresh = kFreshAttitude | kFreshRate;
  h.service.on_measurement(m0, 0);
  h.service.on_actuator(act(0, 9.0), 0);
  h.service.on_measurement(m1, 0);
  h.service.on_actuator(act(1, 11.0), 0);

  const VehicleConfig& c = h.setup.vehicles[0];
  VelocityEstimator ref(c.velocity, c.observer, c.observer_initial, 4);
  const EstimatorInput in0 = estimator_input({m0.x, m0.fresh});
  const EstimatorInput in1 = estimator_input({m1.x, m1.fresh});
  ref.update(in0, 9.0, 0.001);
  const ObserverOutput e1 = ref.output(in1);
  ref.update(in1, 11.0, 0.001);
  ASSERT_EQ(h.estimates.size(), 2u);
  EXPECT_EQ(h.estimates[1].estimate.p_tilde_W, Vec3::Zero());  // a prediction
  EXPECT_EQ(h.estimates[1].estimate.p_hat_dot_W, e1.p_hat_dot_W);
  expect_same(h.service.state(0), ref.state());

  // A finite-difference vehicle: p_hat is the measured position.
  RoleSetup fd = paper_setup(Mode::Lockstep);
  fd.vehicles[0].velocity.source = VelocitySource::FiniteDifference;
  Harness g(fd);
  g.service.on_measurement(meas(0), 0);
  EXPECT_EQ(g.estimates[0].estimate.p_hat_W, meas(0).x.p_W);
}

TEST(ObserverService, LockstepIgnoresReplaysAndRefusesASampleTwoStepsAhead) {
  Harness h(paper_setup(Mode::Lockstep));
  h.service.on_measurement(meas(0), 0);
  h.service.on_measurement(meas(0), 0);  // a replay: no second estimate
  EXPECT_EQ(h.estimates.size(), 1u);
  EXPECT_THROW(h.service.on_measurement(meas(2), 0), std::runtime_error);
  EXPECT_THROW(h.service.on_actuator(act(2, 9.8), 0), std::runtime_error);
}

TEST(ObserverService, LockstepIsDoneWithTheActuatorOfTheLastStep) {
  Harness h(paper_setup(Mode::Lockstep, 1, 2));
  for (long k = 0; k <= 2; ++k) {
    EXPECT_FALSE(h.service.done());
    h.service.on_measurement(meas(k), 0);
    h.service.on_actuator(act(k, 9.8), 0);
  }
  EXPECT_TRUE(h.service.done());
  EXPECT_TRUE(h.service.stepping());
}

TEST(ObserverService, RealtimeCatchesUpMissedStepsOnePeriodAtATime) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_measurement(meas(0), 0);
  h.service.on_actuator(act(0, 9.5), 1 * kMs);  // state at step 1
  // Measurements 1 and 2 lost; 3 comes: the state goes 1 -> 3 with the held measurement and
  // thrust, in two updates of 2 ms (not one of 4 ms), then estimate_3.
  h.service.on_measurement(meas(3), 7 * kMs);

  const VehicleConfig& c = h.setup.vehicles[0];
  Observer ref(c.observer, c.observer_initial);
  const Mat3 R0 = rotation(meas(0).x.Q_WB);
  for (int i = 0; i < 3; ++i) ref.update(meas(0).x.p_W, R0, 9.5, 0.002);
  ASSERT_EQ(h.estimates.size(), 2u);
  EXPECT_EQ(h.estimates[1].stamp.step, 3);
  const ObserverOutput e3 = ref.output(meas(3).x.p_W, rotation(meas(3).x.Q_WB));
  EXPECT_EQ(h.estimates[1].estimate.p_hat_W, e3.p_hat_W);
  EXPECT_EQ(h.estimates[1].estimate.v_hat_W, e3.v_hat_W);
}

TEST(ObserverService, RealtimeAnswersARepeatedStepWithTheSameEstimate) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_measurement(meas(0), 0);
  h.service.on_actuator(act(0, 9.5), 1 * kMs);
  h.service.on_measurement(meas(0), 2 * kMs);  // the plant repeats step 0 until the loop closes
  ASSERT_EQ(h.estimates.size(), 1u);
  ASSERT_EQ(h.repeats.size(), 1u);
  EXPECT_EQ(h.repeats[0].stamp.step, 0);
  EXPECT_EQ(h.repeats[0].estimate.p_hat_W, h.estimates[0].estimate.p_hat_W);
}

TEST(ObserverService, RealtimeJoiningAFlightUnderWayStartsAtTheMeasuredPositionAtRest) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_measurement(meas(500), 0);
  ASSERT_EQ(h.estimates.size(), 1u);
  EXPECT_EQ(h.estimates[0].estimate.p_hat_W, meas(500).x.p_W);
  EXPECT_EQ(h.estimates[0].estimate.v_hat_W, Vec3::Zero());
  EXPECT_EQ(h.estimates[0].estimate.p_tilde_W, Vec3::Zero());
  EXPECT_EQ(h.log.count(Event::Level::Info), 1u);
}

TEST(ObserverService, RealtimeUsesTheFailsafeThrustOnceTheActuatorLinkIsSilent) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_measurement(meas(0), 0);
  h.service.on_actuator(act(0, 15.0), 0);  // state at step 1
  // 0.3 s later (> the 0.25 s timeout, < 1.25 s: the Level phase) measurement 1 comes: the
  // plant flies the failsafe now, so the state advances with its thrust, not 15 N.
  h.service.on_measurement(meas(1), 300 * kMs);
  h.service.on_measurement(meas(2), 302 * kMs);
  EXPECT_EQ(h.service.failsafe_entries(), 1);

  const VehicleConfig& c = h.setup.vehicles[0];
  Observer ref(c.observer, c.observer_initial);
  ref.update(meas(0).x.p_W, rotation(meas(0).x.Q_WB), 15.0, 0.002);
  RigidBodyParams nominal = c.plant;
  nominal.mass = c.observer.mass;
  RigidBodyState x = meas(1).x;
  x.p_W = ref.state().p_hat_W;
  x.v_W = ref.state().v_hat_W;
  const double T =
      failsafe_command(h.setup.realtime.failsafe, nominal, x, FailsafePhase::Level).thrust;
  EXPECT_NE(T, 15.0);
  ref.update(meas(1).x.p_W, rotation(meas(1).x.Q_WB), T, 0.002);
  expect_same(h.service.state(0), ref.state());

  // A fresh thrust ends it: said once each way.
  h.service.on_actuator(act(2, 9.8), 303 * kMs);
  EXPECT_EQ(h.log.count(Event::Level::Warn), 2u);
}

TEST(ObserverService, IgnoresVehiclesItDoesNotServe) {
  Harness h(paper_setup(Mode::Lockstep, 2));
  h.service.on_measurement(meas(0, 7), 0);
  h.service.on_actuator(act(0, 9.8, 7), 0);
  EXPECT_TRUE(h.estimates.empty());
}
