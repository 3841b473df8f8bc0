// The paper's Section 5 scenario, closed loop, from deploy/scenarios/paper.yaml: what the paper
// reports in Figs. 3-6 (docs/math.md, "The paper's scenario"; the README lists them).
#include <gtest/gtest.h>

#include <cmath>

#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/metrics.h"
#include "quad/scenario/scenario_loader.h"

namespace quad {
namespace {

struct PaperRun {
  std::vector<VehicleSample> samples;
};

const PaperRun& paper_run(FilterReading reading = FilterReading::Cutoff) {
  static PaperRun runs[2];
  PaperRun& run = runs[reading == FilterReading::Cutoff ? 0 : 1];
  if (run.samples.empty()) {
    Scenario s = load_scenario(QUAD_SOURCE_DIR "/deploy/scenarios/paper.yaml");
    s.vehicles[0].position.reading = reading;
    VehicleLoop loop(s.vehicles[0], s.dt);
    for (long k = 0; k <= s.steps(); ++k) run.samples.push_back(loop.step());
  }
  return run;
}

TEST(PaperScenario, TrackingAndObserverErrorsAreSmallAfter20s) {
  // Continuous time they go to 0; sampled at 1 kHz a residual of order dt remains
  // (|dp| ~ 1e-4 m, falling linearly with dt: docs/math.md, "Step size").
  const auto& run = paper_run();
  ASSERT_EQ(run.samples.size(), 40001u);
  for (const auto& s : run.samples) {
    if (s.t < 20.0) continue;
    const SampleErrors e = errors(s);
    ASSERT_LT(e.err_p, 1e-3) << "t=" << s.t;
    ASSERT_LT(e.err_p_obs, 1e-5) << "t=" << s.t;
    ASSERT_LT(e.err_v_obs, 1e-3) << "t=" << s.t;
    ASSERT_LT(e.dq_eps, 1e-4) << "t=" << s.t;
    ASSERT_GT(e.dq_eta, 1.0 - 1e-8) << "t=" << s.t;
  }
}

TEST(PaperScenario, TransientStartsLargeBecauseTheObserverStartsAtZero) {
  // |p(0) - p_hat(0)| = |(2.5, 2.5, 0)| = 3.54 m; |p_d(0) - p(0)| = |(0.5, -2.5, 2.5)| = 3.57 m.
  const SampleErrors e0 = errors(paper_run().samples.front());
  EXPECT_NEAR(e0.err_p_obs, std::sqrt(12.5), 1e-12);
  EXPECT_NEAR(e0.err_p, std::sqrt(0.25 + 6.25 + 6.25), 1e-12);
}

TEST(PaperScenario, ThrustIsAboutTenNewtonsAfterTheTransient) {
  // Hover needs m g = 9.8 N; the 0.5 m, 10 s vertical oscillation adds
  // m 0.5 (2 pi/10)^2 = 0.197 N either way, so T stays within 9.8 +- 0.2 (plus a margin).
  double lo = 1e9, hi = -1e9, peak = 0.0;
  for (const auto& s : paper_run().samples) {
    peak = std::max(peak, s.setpoint.thrust);
    if (s.t < 20.0) continue;
    lo = std::min(lo, s.setpoint.thrust);
    hi = std::max(hi, s.setpoint.thrust);
  }
  EXPECT_GT(lo, 9.8 - 0.197 - 0.01);
  EXPECT_LT(hi, 9.8 + 0.197 + 0.01);
  EXPECT_GT(hi - lo, 0.35);  // it follows the vertical oscillation
  EXPECT_GT(peak, 20.0);     // the transient needs large thrust
}

TEST(PaperScenario, EstimatedInertiaStaysBoundedAndDoesNotConvergeToTheTrueOne) {
  // The trajectory is not persistently exciting (paper, Fig. 5).
  const Vec3 J(0.01, 0.05, 0.05);
  double max_norm = 0.0;
  for (const auto& s : paper_run().samples)
    max_norm = std::max(max_norm, s.actuator.theta_hat.norm());
  const Vec3 final = paper_run().samples.back().actuator.theta_hat;
  EXPECT_LT(max_norm, 1.0);
  EXPECT_GT((final - J).norm(), 0.2 * J.norm());
}

TEST(PaperScenario, TorqueAfterTheTransientIsWhatTheSlowTiltNeeds) {
  // Tracking, the vehicle tilts by a_h/g toward the centre of the circle, with
  // a_h = 3 (2 pi/40)^2 = 0.074 m/s^2 -> tilt 0.0075 rad, turning at W = 2 pi/40 rad/s (the
  // vertical oscillation needs no tilt). So w_dot ~ tilt W^2 = 1.9e-4 rad/s^2 and
  // |tau| ~ J_yy w_dot = 9e-6 N m. (The paper says "about +-0.02 N m": see docs/math.md, "Errata".)
  double hi = 0.0;
  for (const auto& s : paper_run().samples)
    if (s.t >= 20.0) hi = std::max(hi, s.actuator.tau_B.norm());
  EXPECT_GT(hi, 2e-6);
  EXPECT_LT(hi, 5e-5);
}

TEST(PaperScenario, TimeConstantReadingOfTheFilterAlsoConverges) {
  // lambda = 5 read as a time constant: w_d_dot lags far more, but the loop still tracks.
  const auto& run = paper_run(FilterReading::TimeConstant);
  const SampleErrors e = errors(run.samples.back());
  EXPECT_LT(e.err_p, 0.05);
  EXPECT_LT(e.dq_eps, 0.02);
}

}  // namespace
}  // namespace quad
