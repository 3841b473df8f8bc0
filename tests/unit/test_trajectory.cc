// Trajectories: the paper's eq. (36) values, and every analytic derivative against a central
// finite difference of the one below it.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "quad/trajectory/trajectory.h"

namespace quad {

// How gtest shows a parameter (in test names too): kind and period, not the struct's bytes.
void PrintTo(const TrajectorySpec& s, std::ostream* os) {
  *os << "kind " << static_cast<int>(s.kind) << ", period " << s.period << " s";
}

namespace {

TEST(Trajectory, PaperEquation36) {
  // p_d(t) = (3 cos(2 pi t/40), 3 sin(2 pi t/40), 0.5 cos(2 pi t/10) + 2).
  const TrajectorySpec s = paper_trajectory();
  for (double t : {0.0, 2.5, 10.0, 17.3, 40.0}) {
    const TrajectorySample x = evaluate(s, t);
    EXPECT_NEAR(x.p_W.x(), 3 * std::cos(2 * M_PI * t / 40), 1e-14);
    EXPECT_NEAR(x.p_W.y(), 3 * std::sin(2 * M_PI * t / 40), 1e-14);
    EXPECT_NEAR(x.p_W.z(), 0.5 * std::cos(2 * M_PI * t / 10) + 2, 1e-14);
  }
  // At t = 0: v_d = (0, 3 * 2 pi/40, 0), a_d = (-3 (2 pi/40)^2, 0, -0.5 (2 pi/10)^2).
  const TrajectorySample x0 = evaluate(s, 0.0);
  EXPECT_NEAR(x0.v_W.y(), 3 * 2 * M_PI / 40, 1e-14);
  EXPECT_NEAR(x0.a_W.x(), -3 * std::pow(2 * M_PI / 40, 2), 1e-14);
  EXPECT_NEAR(x0.a_W.z(), -0.5 * std::pow(2 * M_PI / 10, 2), 1e-14);
}

TEST(Trajectory, HoverIsStill) {
  TrajectorySpec s;
  s.centre_W = Vec3(1, -2, 3);
  const TrajectorySample x = evaluate(s, 12.0);
  EXPECT_EQ(x.p_W, Vec3(1, -2, 3));
  EXPECT_EQ(x.v_W.norm() + x.a_W.norm() + x.j_W.norm(), 0.0);
}

class DerivativeCheck : public ::testing::TestWithParam<TrajectorySpec> {};

TEST_P(DerivativeCheck, AnalyticDerivativesMatchFiniteDifferences) {
  const TrajectorySpec s = GetParam();
  const double h = 1e-5;
  for (double t : {0.0, 0.7, 3.1, 11.9}) {
    const TrajectorySample a = evaluate(s, t - h), b = evaluate(s, t + h), x = evaluate(s, t);
    EXPECT_LT(((b.p_W - a.p_W) / (2 * h) - x.v_W).norm(), 1e-7) << "v at t=" << t;
    EXPECT_LT(((b.v_W - a.v_W) / (2 * h) - x.a_W).norm(), 1e-7) << "a at t=" << t;
    EXPECT_LT(((b.a_W - a.a_W) / (2 * h) - x.j_W).norm(), 1e-7) << "j at t=" << t;
  }
}

TrajectorySpec circle() {
  TrajectorySpec s;
  s.kind = TrajectoryKind::Circle;
  s.centre_W = Vec3(5, 0, 1.5);
  s.radius_x = 2.0;
  s.radius_y = 1.0;
  s.period = 8.0;
  s.phase = 0.4;
  s.z_amplitude = 0.3;
  s.z_period = 5.0;
  s.z_phase = 1.0;
  return s;
}

TrajectorySpec eight() {
  TrajectorySpec s = circle();
  s.kind = TrajectoryKind::FigureEight;
  return s;
}

// Named by position (paper, circle, eight): the default name prints the struct's bytes,
// padding included, which differ from build to build.
std::string kind_name(const ::testing::TestParamInfo<TrajectorySpec>& p) {
  static const char* const kNames[] = {"paper", "circle", "eight"};
  return kNames[p.index];
}
INSTANTIATE_TEST_SUITE_P(Kinds, DerivativeCheck,
                         ::testing::Values(paper_trajectory(), circle(), eight()), kind_name);

TEST(Trajectory, CentreAndPhaseOffsetAVehicle) {
  // Same circle, phase pi: the two vehicles are a diameter apart at every instant.
  TrajectorySpec a = circle(), b = circle();
  b.phase += M_PI;
  b.z_phase += M_PI;
  for (double t : {0.0, 1.0, 2.0}) {
    const Vec3 d = evaluate(a, t).p_W - evaluate(b, t).p_W;
    EXPECT_GE(std::hypot(d.x(), d.y()), 2.0 * 1.0 - 1e-12);  // at least 2 ry apart
  }
  TrajectorySpec c = circle();
  c.centre_W += Vec3(10, 0, 0);
  EXPECT_NEAR((evaluate(c, 1.3).p_W - evaluate(a, 1.3).p_W - Vec3(10, 0, 0)).norm(), 0, 1e-14);
}

TEST(Trajectory, FigureEightCrossesItsCentreTwicePerPeriod) {
  TrajectorySpec s = eight();
  s.phase = 0.0;
  EXPECT_LT((evaluate(s, 0.0).p_W.head<2>() - s.centre_W.head<2>()).norm(), 1e-12);
  EXPECT_LT((evaluate(s, s.period / 2).p_W.head<2>() - s.centre_W.head<2>()).norm(), 1e-12);
}

}  // namespace
}  // namespace quad
