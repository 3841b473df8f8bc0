// The position loop, eqs. (7)-(11): thrust and desired attitude reproduce u + g z0; the desired
// angular velocity is the body-frame rate of R_d (erratum of eq. 11); the w_d filter follows
// either reading of the paper; the eq. (9) singularity stays finite.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quad/position_controller/position_controller.h"

namespace quad {
namespace {

ObserverOutput estimate_at(const Vec3& p_hat, const Vec3& v_hat) {
  ObserverOutput e;
  e.p_hat_W = p_hat;
  e.v_hat_W = v_hat;
  e.p_hat_dot_W = v_hat;
  e.v_hat_dot_free_W = -9.8 * z0();
  e.b3_W = z0();
  e.p_tilde_W.setZero();
  return e;
}

TEST(PositionController, ThrustAndDesiredAttitudeReproduceUPlusG) {
  // (T/m) R(Q_d) z0 = u + g z0 with u from eq. (10), eps_zd = 0, |Q_d| = 1; and Q_d equals the
  // printed eq. (9): eta_d = sqrt(1/2 + m (u_z + g)/(2T)), eps_d = m/(2 eta_d T) (-u_y, u_x, 0).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  PositionParams P;
  P.mass = 1.7;
  for (int i = 0; i < 200; ++i) {
    PositionController pc(P);
    const ObserverOutput est =
        estimate_at(Vec3(U(rng), U(rng), U(rng)), Vec3(U(rng), U(rng), U(rng)));
    TrajectorySample ref{Vec3(U(rng), U(rng), U(rng)), Vec3(U(rng), U(rng), U(rng)),
                         Vec3(U(rng), U(rng), U(rng)), Vec3::Zero()};
    const PositionOutput out = pc.update({est, ref}, 1e-3);
    const Vec3 u = ref.a_W + P.K1 * (ref.p_W - est.p_hat_W) + P.K2 * (ref.v_W - est.v_hat_W);
    EXPECT_LT((out.u_W - u).norm(), 1e-12);
    EXPECT_LT(((out.thrust / P.mass) * rotation(out.Q_d) * z0() - (u + 9.8 * z0())).norm(), 1e-11);
    EXPECT_NEAR(out.Q_d.norm(), 1.0, 1e-14);
    EXPECT_EQ(out.Q_d.eps.z(), 0.0);
    const double T = out.thrust, m = P.mass;
    const double eta = std::sqrt(0.5 + m * (u.z() + 9.8) / (2 * T));
    EXPECT_NEAR(out.Q_d.eta, eta, 1e-12);
    EXPECT_LT((out.Q_d.eps - m / (2 * eta * T) * Vec3(-u.y(), u.x(), 0)).norm(), 1e-12);
  }
}

// A smooth thrust direction n(t) = f(t)/|f(t)| with analytic n_dot.
struct Direction {
  Vec3 n, n_dot;
};
Direction direction_at(double t) {
  const Vec3 f(std::sin(t), 0.5 * std::cos(2 * t), 9.8 + std::sin(3 * t));
  const Vec3 f_dot(std::cos(t), -std::sin(2 * t), 3 * std::cos(3 * t));
  const Vec3 n = f.normalized();
  return {n, (Mat3::Identity() - n * n.transpose()) * f_dot / f.norm()};
}

// max over t of |R_d' (R_d(t+h) - R_d(t-h))/(2h) - S(w)| for a rate formula w(Q_d, Q_d_dot).
template <typename Rate>
double rate_mismatch(Rate rate) {
  const double h = 1e-6;
  double worst = 0.0;
  for (double t = 0.0; t < 3.0; t += 0.1) {
    const Direction d = direction_at(t);
    const AttitudeFromDirection a = attitude_from_direction(d.n, d.n_dot);
    const Mat3 Rd = rotation(a.Q_d);
    const Mat3 dR = (rotation(attitude_from_direction(direction_at(t + h).n, Vec3::Zero()).Q_d) -
                     rotation(attitude_from_direction(direction_at(t - h).n, Vec3::Zero()).Q_d)) /
                    (2 * h);
    worst = std::max(worst, (Rd.transpose() * dR - skew(rate(a))).norm());
  }
  return worst;
}

TEST(DesiredAngularVelocity, IsTheBodyFrameRateOfRd) {
  // Erratum of eq. (11): w_d = 2 (-eta_dot eps + (eta I - S(eps)) eps_dot) gives R_d' R_d_dot.
  EXPECT_LT(rate_mismatch([](const AttitudeFromDirection& a) { return a.w_d_B; }), 1e-6);
}

TEST(DesiredAngularVelocity, PrintedEquation11GivesTheWorldFrameRateInstead) {
  // The paper's bracket transposed: 2 (-eta_dot eps + (eta I + S(eps)) eps_dot) = R_d w_d.
  const auto printed = [](const AttitudeFromDirection& a) -> Vec3 {
    return 2.0 * (-a.Q_d_dot.eta * a.Q_d.eps +
                  (a.Q_d.eta * Mat3::Identity() + skew(a.Q_d.eps)) * a.Q_d_dot.eps);
  };
  EXPECT_GT(rate_mismatch(printed), 1e-3);
  // ... and it is exactly the world-frame rate R_d w_d.
  const Direction d = direction_at(0.7);
  const AttitudeFromDirection a = attitude_from_direction(d.n, d.n_dot);
  EXPECT_LT((printed(a) - rotation(a.Q_d) * a.w_d_B).norm(), 1e-12);
}

TEST(DesiredAngularVelocity, ControllerChainThroughUDotMatchesFiniteDifference) {
  // Drive the controller with a consistent estimate (p_hat_dot, v_hat_dot are the true rates of
  // p_hat(t), v_hat(t)) and compare w_d with the finite-difference rate of its own R_d.
  const PositionParams P;
  const TrajectorySpec spec = paper_trajectory();
  const auto estimate = [&](double t) {
    ObserverOutput e;
    e.p_hat_W = Vec3(2 * std::cos(t), std::sin(2 * t), 1 + 0.3 * t);
    e.v_hat_W = Vec3(std::sin(t), std::cos(t), 0.2 * t);
    e.p_hat_dot_W = Vec3(-2 * std::sin(t), 2 * std::cos(2 * t), 0.3);
    const Vec3 v_hat_dot(std::cos(t), -std::sin(t), 0.2);
    e.b3_W = rotation(from_axis_angle(Vec3(1, 1, 0), 0.2)) * z0();
    // v_hat_dot = (T/m) b3 + free part, with T from eq. (8) computed here independently.
    const TrajectorySample r = evaluate(spec, t);
    const Vec3 u = r.a_W + P.K1 * (r.p_W - e.p_hat_W) + P.K2 * (r.v_W - e.v_hat_W);
    const double T = P.mass * (u + P.gravity * z0()).norm();
    e.v_hat_dot_free_W = v_hat_dot - (T / P.mass) * e.b3_W;
    return e;
  };
  const auto Rd_at = [&](double t) {
    PositionController pc(P);
    return rotation(pc.update({estimate(t), evaluate(spec, t)}, 1e-3).Q_d);
  };
  const double h = 1e-6;
  for (double t : {0.0, 0.4, 1.3, 2.2}) {
    PositionController pc(P);
    const PositionOutput out = pc.update({estimate(t), evaluate(spec, t)}, 1e-3);
    const Mat3 dR = (Rd_at(t + h) - Rd_at(t - h)) / (2 * h);
    EXPECT_LT((rotation(out.Q_d).transpose() * dR - skew(out.w_d_B)).norm(), 1e-5) << "t=" << t;
  }
}

TEST(DirtyDerivative, CutoffReadingHasTimeConstantOneOverLambda) {
  // Ramp x = c t from x(0) = 0: y(t) = c (1 - exp(-t/tau)); lambda = 5 rad/s -> tau = 0.2 s.
  PositionParams P;
  P.reading = FilterReading::Cutoff;
  const double tau = P.filter_time_constant(), dt = 1e-4, c = 3.0;
  EXPECT_DOUBLE_EQ(tau, 0.2);
  DirtyDerivativeState s;
  Vec3 y;
  for (int k = 0; k <= 2000; ++k) {  // to t = 0.2 s = tau
    y = dirty_derivative(s, Vec3(c * k * dt, 0, 0), tau, dt);
    if (k == 0) {
      EXPECT_EQ(y.norm(), 0.0);  // starts at 0
    }
  }
  EXPECT_NEAR(y.x(), c * (1 - std::exp(-1.0)), 2e-3);
}

TEST(DirtyDerivative, TimeConstantReadingIsTwentyFiveTimesSlower) {
  // s/(lambda s + 1) with lambda = 5 s: after 1 s a ramp's derivative is c (1 - e^{-1/5}).
  PositionParams P;
  P.reading = FilterReading::TimeConstant;
  const double tau = P.filter_time_constant(), dt = 1e-3, c = 3.0;
  EXPECT_DOUBLE_EQ(tau, 5.0);
  DirtyDerivativeState s;
  Vec3 y;
  for (int k = 0; k <= 1000; ++k) y = dirty_derivative(s, Vec3(0, c * k * dt, 0), tau, dt);
  EXPECT_NEAR(y.y(), c * (1 - std::exp(-0.2)), 2e-3);
}

TEST(Singularity, FreeFallCommandWithTiltLimitStaysFiniteAndLevel) {
  // u = (0, 0, -g) makes f = 0 (and u slightly below it points f down): eq. (9) divides by 0.
  PositionParams P;
  P.limits.tilt_max = 45.0 * M_PI / 180.0;
  for (const Vec3& u_target : {Vec3(0, 0, -9.8), Vec3(1e-9, 0, -9.8 - 1e-6), Vec3(0.3, 0, -12.0)}) {
    PositionController pc(P);
    // With p_hat = p_d, v_hat = v_d: u = a_d.
    TrajectorySample ref{Vec3::Zero(), Vec3::Zero(), u_target, Vec3(0.1, 0, 0)};
    const PositionOutput out = pc.update({estimate_at(Vec3::Zero(), Vec3::Zero()), ref}, 1e-3);
    EXPECT_TRUE(std::isfinite(out.thrust));
    EXPECT_TRUE(out.w_d_B.allFinite() && out.w_d_dot_B.allFinite());
    EXPECT_NEAR(out.Q_d.norm(), 1.0, 1e-12);
    const double tilt = std::acos(std::clamp((rotation(out.Q_d) * z0()).z(), -1.0, 1.0));
    EXPECT_LE(tilt, P.limits.tilt_max + 1e-12);
    EXPECT_GE(out.thrust, 0.0);
  }
}

TEST(Singularity, WithoutLimitsTheOutputIsFiniteAndFlagged) {
  const PositionParams P;  // the paper's: no limits
  PositionController pc(P);
  TrajectorySample ref{Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, -9.8), Vec3::Zero()};
  const PositionOutput out = pc.update({estimate_at(Vec3::Zero(), Vec3::Zero()), ref}, 1e-3);
  EXPECT_TRUE(out.singular);
  EXPECT_TRUE(std::isfinite(out.thrust) && out.w_d_B.allFinite() && out.Q_d.eps.allFinite());
}

TEST(Limits, ThrustBoundsClampTheThrust) {
  PositionParams P;
  P.limits.thrust_min = 2.0;
  P.limits.thrust_max = 15.0;
  PositionController pc(P);
  // u = a_d = (0, 0, 20): T = m |u + g z0| = 29.8 N -> clamped to 15 N.
  TrajectorySample ref{Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 20), Vec3::Zero()};
  PositionOutput out = pc.update({estimate_at(Vec3::Zero(), Vec3::Zero()), ref}, 1e-3);
  EXPECT_DOUBLE_EQ(out.thrust, 15.0);
  EXPECT_TRUE(out.thrust_limited);
  ref.a_W = Vec3(0, 0, -9.0);  // T = 0.8 N -> 2 N
  out = pc.update({estimate_at(Vec3::Zero(), Vec3::Zero()), ref}, 1e-3);
  EXPECT_DOUBLE_EQ(out.thrust, 2.0);
}

TEST(PositionParams, ChecksBounds) {
  PositionParams P;
  EXPECT_TRUE(P.check().empty());
  P.K2 = -P.K2;
  EXPECT_FALSE(P.check().empty());
  P = {};
  P.limits.thrust_min = 5.0;
  P.limits.thrust_max = 4.0;
  EXPECT_FALSE(P.check().empty());
  P = {};
  P.lambda = 0.0;
  EXPECT_FALSE(P.check().empty());
}

}  // namespace
}  // namespace quad
