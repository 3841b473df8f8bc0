// Quaternion conventions of docs/math.md, and the erratum of eq. (3): with the body-frame rate of
// eq. (2), eps_dot = 1/2 (eta I + S(eps)) w keeps R(Q(t)) equal to the integrated R(t); the
// printed form 1/2 (eta I - S(eps)) w does not.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "quad/common/quaternion.h"

namespace quad {
namespace {

Quat random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat{n(rng), Vec3(n(rng), n(rng), n(rng))}.normalized();
}

TEST(Quaternion, ProductMatchesRotationProduct) {
  std::mt19937 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Quat a = random_unit(rng), b = random_unit(rng);
    EXPECT_LT((rotation(a * b) - rotation(a) * rotation(b)).norm(), 1e-14);
  }
}

TEST(Quaternion, RotationIsOrthonormalWithUnitDeterminant) {
  std::mt19937 rng(2);
  for (int i = 0; i < 100; ++i) {
    const Mat3 R = rotation(random_unit(rng));
    EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
}

TEST(Quaternion, InverseIsConjugateAndUndoesTheRotation) {
  // The paper prints Q^-1 = {1, -eps}; the inverse of a unit quaternion is {eta, -eps}.
  std::mt19937 rng(3);
  const Quat q = random_unit(rng);
  const Quat e = q.inverse() * q;
  EXPECT_NEAR(e.eta, 1.0, 1e-15);
  EXPECT_LT(e.eps.norm(), 1e-15);
  EXPECT_LT((rotation(q.inverse()) - rotation(q).transpose()).norm(), 1e-14);
}

TEST(Quaternion, QuarterTurnAboutZMapsBodyXToWorldY) {
  // 90 deg about z: eta = cos 45 deg, eps = (0, 0, sin 45 deg); R x_B = y_W (body to world).
  const Quat q = from_axis_angle(Vec3::UnitZ(), M_PI / 2);
  EXPECT_NEAR(q.eta, std::sqrt(0.5), 1e-15);
  EXPECT_LT((rotation(q) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
}

TEST(Quaternion, FromRotationInvertsRotation) {
  std::mt19937 rng(4);
  for (int i = 0; i < 100; ++i) {
    Quat q = random_unit(rng);
    if (q.eta < 0) q = {-q.eta, -q.eps};
    const Quat back = from_rotation(rotation(q));
    EXPECT_NEAR(back.eta, q.eta, 1e-12);
    EXPECT_LT((back.eps - q.eps).norm(), 1e-12);
  }
}

// Integrates Q with a given eps_dot form and R with R_dot = R S(w) side by side, for a body
// tumbling with a time-varying body rate w(t); returns max |R(Q(t)) - R(t)| over 2 s.
template <typename QuatRate>
double quaternion_vs_rotation_drift(QuatRate q_rate) {
  const auto w_of_t = [](double t) {
    return Vec3(1.5 * std::sin(2.0 * t), 0.8 + 0.5 * std::cos(3.0 * t), -1.2 * std::sin(t));
  };
  Quat q = from_axis_angle(Vec3(1, 2, 3), 0.7);
  Mat3 R = rotation(q);
  const double dt = 1e-4;
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * dt;
    // RK4 on Q (renormalised) and on R.
    auto fq = [&](const Quat& x, double tt) { return q_rate(x, w_of_t(tt)); };
    auto add = [](const Quat& x, const Quat& d, double h) {
      return Quat{x.eta + h * d.eta, x.eps + h * d.eps};
    };
    const Quat k1 = fq(q, t), k2 = fq(add(q, k1, dt / 2), t + dt / 2),
               k3 = fq(add(q, k2, dt / 2), t + dt / 2), k4 = fq(add(q, k3, dt), t + dt);
    q = Quat{q.eta + dt / 6 * (k1.eta + 2 * k2.eta + 2 * k3.eta + k4.eta),
             q.eps + dt / 6 * (k1.eps + 2 * k2.eps + 2 * k3.eps + k4.eps)}
            .normalized();
    auto fR = [&](const Mat3& x, double tt) -> Mat3 { return x * skew(w_of_t(tt)); };
    const Mat3 r1 = fR(R, t), r2 = fR(R + dt / 2 * r1, t + dt / 2),
               r3 = fR(R + dt / 2 * r2, t + dt / 2), r4 = fR(R + dt * r3, t + dt);
    R += dt / 6 * (r1 + 2 * r2 + 2 * r3 + r4);
    worst = std::max(worst, (rotation(q) - R).norm());
  }
  return worst;
}

TEST(QuaternionKinematics, BodyRateFormTracksIntegratedRotation) {
  EXPECT_LT(quaternion_vs_rotation_drift(derivative_body_rate), 1e-9);
}

TEST(QuaternionKinematics, PrintedEquation3FormDivergesWithBodyRate) {
  // The paper's eq. (3): eps_dot = 1/2 (eta I - S(eps)) w is the world-frame-rate form.
  const auto printed = [](const Quat& q, const Vec3& w) {
    return Quat{-0.5 * q.eps.dot(w), 0.5 * (q.eta * w - q.eps.cross(w))};
  };
  EXPECT_GT(quaternion_vs_rotation_drift(printed), 0.1);
}

}  // namespace
}  // namespace quad
