// What the observer integrates while the plant flies its failsafe (observer_main.cc): the
// stale command the plant no longer applies, or the failsafe law's thrust evaluated on the
// observer's own estimate. A vehicle climbing at 0.5 m/s, tilted 0.2 rad, whose last command
// was 1.3 m g, goes into the failsafe (level, altitude hold) for 1.5 s; the observer (Table 1
// gains) gets the measured position and attitude every 2 ms, as in real time.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/observer/observer.h"
#include "quad/plant/failsafe.h"

namespace quad {
namespace {

struct Errors {
  double stale, failsafe;  // max |p - p_hat| over the failsafe [m]
};

Errors fly() {
  const FailsafeConfig fs;
  const RigidBodyParams body;  // 1 kg, the paper's vehicle
  const RigidBody plant(body);
  RigidBodyState x;
  x.p_W = Vec3(0, 0, 2);
  x.v_W = Vec3(0, 0, 0.5);
  x.Q_WB = Quat{std::cos(0.1), Vec3(std::sin(0.1), 0, 0)};  // 0.2 rad about x
  ObserverParams op;  // Table 1: L1 = diag(10, 15, 16), L2 = diag(16, 36, 60), m = 1
  const ObserverState start{x.p_W, x.v_W};  // converged when the commands stop
  Observer stale(op, start), model(op, start);
  const double stale_thrust = 1.3 * body.mass * body.gravity;  // [N]
  Errors e{0, 0};
  const double dt = 0.002;
  for (int k = 0; k < 750; ++k) {  // 1.5 s
    // The observer's failsafe thrust from its estimate, with the measured attitude.
    RigidBodyState est = x;
    est.p_W = model.state().p_hat_W;
    est.v_W = model.state().v_hat_W;
    const double t_model = failsafe_command(fs, body, est, FailsafePhase::Level).thrust;
    stale.update(x.p_W, rotation(x.Q_WB), stale_thrust, dt);
    model.update(x.p_W, rotation(x.Q_WB), t_model, dt);
    for (int i = 0; i < 2; ++i)  // the plant: 1 ms physics, the failsafe on its true state
      x = plant.step(x, failsafe_command(fs, body, x, FailsafePhase::Level), 0.001);
    e.stale = std::max(e.stale, (x.p_W - stale.state().p_hat_W).norm());
    e.failsafe = std::max(e.failsafe, (x.p_W - model.state().p_hat_W).norm());
  }
  return e;
}

TEST(ObserverInTheFailsafe, TheFailsafeThrustKeepsTheEstimateWhereTheStaleOneDrifts) {
  const Errors e = fly();
  // The stale command is 0.3 g too strong along a thrust axis the failsafe levels: the
  // observer's z error settles near 0.3 g / L2_z = 2.94 / 60 = 0.049 m.
  EXPECT_GT(e.stale, 0.03);
  EXPECT_LT(e.failsafe, 0.2 * e.stale)
      << "stale " << e.stale << " m, failsafe " << e.failsafe << " m";
  RecordProperty("max_err_stale_m", std::to_string(e.stale));
  RecordProperty("max_err_failsafe_m", std::to_string(e.failsafe));
}

}  // namespace
}  // namespace quad
