// The surroundings (plant/include/quad/plant/environment.h, dryden.h) and their effect on the
// rigid body (rigid_body.h): drag against the analytic terminal velocity, external forces and
// torques against closed-form motions, gusts and disturbance shapes against their formulas,
// and the Dryden filter's variance and autocorrelation against the specification's.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quad/plant/environment.h"
#include "quad/plant/plant_model.h"
#include "quad/plant/rigid_body.h"

namespace quad {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Hovering, level body (T = m g) under a constant environment for `seconds`.
RigidBodyState fly(const RigidBodyParams& b, const Environment& env, double seconds,
                   const Quat& attitude = Quat()) {
  const RigidBody body(b);
  RigidBodyState x;
  x.Q_WB = attitude;
  const double dt = 0.01;
  for (int n = 0; n < std::lround(seconds / dt); ++n)
    x = body.step(x, {b.mass * b.gravity, Vec3::Zero()}, dt, &env);
  return x;
}

TEST(Drag, AConstantForceAgainstDragReachesTheTerminalVelocity) {
  RigidBodyParams b;  // 1 kg
  b.mass = 2.0;
  b.drag = Vec3(0.5, 0.5, 0.8);
  Environment env;
  env.force_W = Vec3(1.0, 0.0, 0.0);
  // m v' = F - D v: v(t) = (F / D) (1 - exp(-D t / m)); F / D = 2 m/s, m / D = 4 s.
  const RigidBodyState x = fly(b, env, 3.0);
  EXPECT_NEAR(x.v_W.x(), 2.0 * (1.0 - std::exp(-3.0 / 4.0)), 1e-9);
  EXPECT_NEAR(fly(b, env, 60.0).v_W.x(), 2.0, 1e-6);  // 15 time constants
  EXPECT_NEAR(x.v_W.y(), 0.0, 1e-15);
  EXPECT_NEAR(x.v_W.z(), 0.0, 1e-12);
}

TEST(Drag, AVehicleAtRestIsCarriedToTheWindSpeed) {
  RigidBodyParams b;
  b.drag = Vec3(0.25, 0.25, 0.25);
  Environment env;
  env.wind_W = Vec3(3.0, -1.0, 0.0);
  // v' = (D / m)(v_wind - v): v(t) = v_wind (1 - exp(-D t / m)), m / D = 4 s.
  const RigidBodyState x = fly(b, env, 2.0);
  const double f = 1.0 - std::exp(-2.0 / 4.0);
  EXPECT_NEAR(x.v_W.x(), 3.0 * f, 1e-9);
  EXPECT_NEAR(x.v_W.y(), -1.0 * f, 1e-9);
}

TEST(Drag, TheCoefficientsAreTheBodysAxes) {
  RigidBodyParams b;
  b.drag = Vec3(1.0, 4.0, 1.0);  // much more drag sideways (body y)
  Environment env;
  env.force_W = Vec3(2.0, 0.0, 0.0);
  // Yawed by 90 degrees, body y points along -x_W: the force along x_W meets D_y = 4, and the
  // terminal speed is 2 / 4 = 0.5 m/s (level: 2 / 1 = 2 m/s).
  const Quat yaw90{std::cos(kPi / 4.0), Vec3(0.0, 0.0, std::sin(kPi / 4.0))};
  EXPECT_NEAR(fly(b, env, 60.0, yaw90).v_W.x(), 0.5, 1e-6);
  EXPECT_NEAR(fly(b, env, 60.0).v_W.x(), 2.0, 1e-6);
}

TEST(Drag, AYawedBodysDragIsRDRTransposeNotItsTranspose) {
  // At 90 degrees R D R' and R' D R agree; at 30 they do not. The terminal velocity is
  // (R D R')^-1 F = R D^-1 R' F: with F = (2, 0, 0) and D = diag(1, 4, 1),
  //   v_x = 2 cos^2 + 0.5 sin^2 = 1.625,  v_y = 1.5 sin cos = +0.6495 m/s
  // (the wrong frame, R' D R, gives v_y = -0.6495).
  RigidBodyParams b;
  b.drag = Vec3(1.0, 4.0, 1.0);
  Environment env;
  env.force_W = Vec3(2.0, 0.0, 0.0);
  const double psi = kPi / 6.0;
  const Quat yaw30{std::cos(psi / 2.0), Vec3(0.0, 0.0, std::sin(psi / 2.0))};
  const RigidBodyState x = fly(b, env, 60.0, yaw30);
  EXPECT_NEAR(x.v_W.x(), 2.0 * std::cos(psi) * std::cos(psi) + 0.5 * std::sin(psi) * std::sin(psi),
              1e-6);
  EXPECT_NEAR(x.v_W.y(), 1.5 * std::sin(psi) * std::cos(psi), 1e-6);
}

TEST(ExternalTorque, SpinsTheBodyAsJInverseTau) {
  RigidBodyParams b;  // J_z = 0.05 kg m^2
  Environment env;
  env.torque_B = Vec3(0.0, 0.0, 0.01);
  // About one principal axis the gyroscopic term vanishes: w_z(t) = tau t / J_z = 0.2 t.
  const RigidBodyState x = fly(b, env, 1.5);
  EXPECT_NEAR(x.w_B.z(), 0.2 * 1.5, 1e-12);
  // The attitude turned by w_z t^2 / 2 about z: 0.225 rad.
  EXPECT_NEAR(2.0 * std::atan2(x.Q_WB.eps.z(), x.Q_WB.eta), 0.1 * 1.5 * 1.5, 1e-7);
}

TEST(Environment, NoSurroundingsIsThePapersBodyBitForBit) {
  // PlantModel without an environment integrates RigidBody::step as before; zero surroundings
  // add exact zeros, so even they change no bit.
  RigidBodyParams b;
  const RigidBody body(b);
  const PlantModel model(b, std::nullopt);
  RigidBodyState x;
  x.w_B = Vec3(0.3, -0.2, 0.1);
  x.v_W = Vec3(1.0, 2.0, -0.5);
  const RigidBodyInput u{12.0, Vec3(0.01, 0.02, -0.03)};
  const Environment still;
  const RigidBodyState a = body.step(x, u, 0.001);
  const RigidBodyState c =
      model.step({x, Vec4::Zero(), false}, {u.thrust, u.tau_B}, 0.001).next.body;
  const RigidBodyState d = body.step(x, u, 0.001, &still);
  for (const RigidBodyState* y : {&c, &d}) {
    EXPECT_EQ(a.p_W, y->p_W);
    EXPECT_EQ(a.v_W, y->v_W);
    EXPECT_EQ(a.Q_WB.eta, y->Q_WB.eta);
    EXPECT_EQ(a.Q_WB.eps, y->Q_WB.eps);
    EXPECT_EQ(a.w_B, y->w_B);
  }
}

TEST(Gust, IsOneMinusCosineOverItsDuration) {
  const Gust g{2.0, 1.0, Vec3(4.0, 0.0, -2.0)};
  EXPECT_EQ(gust_wind(g, 1.99), Vec3::Zero());
  EXPECT_NEAR(gust_wind(g, 2.0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(gust_wind(g, 2.25).x(), 4.0 * 0.5 * (1.0 - std::cos(kPi / 2.0)), 1e-12);  // 2
  EXPECT_NEAR(gust_wind(g, 2.5).x(), 4.0, 1e-12);  // the peak, at the middle
  EXPECT_NEAR(gust_wind(g, 2.5).z(), -2.0, 1e-12);
  EXPECT_NEAR(gust_wind(g, 3.0).norm(), 0.0, 1e-12);
  EXPECT_EQ(gust_wind(g, 3.01), Vec3::Zero());
}

TEST(Disturbance, ShapesFollowTheirFormulas) {
  Disturbance c;
  c.value = Vec3(1.0, 2.0, 3.0);
  EXPECT_EQ(c.at_time(7.0), c.value);
  Disturbance s = c;
  s.shape = Disturbance::Shape::Step;
  s.at = 5.0;
  EXPECT_EQ(s.at_time(4.999), Vec3::Zero());
  EXPECT_EQ(s.at_time(5.0), c.value);
  Disturbance w = c;
  w.shape = Disturbance::Shape::Sine;
  w.frequency = 0.5;
  w.phase = 0.3;
  EXPECT_NEAR(w.at_time(0.7).y(), 2.0 * std::sin(2.0 * kPi * 0.5 * 0.7 + 0.3), 1e-12);
}

TEST(EnvironmentModel, SumsMeanGustsAndDisturbancesAtEachStepStart) {
  EnvironmentParams p;
  p.wind.mean_W = Vec3(1.0, 0.0, 0.0);
  p.wind.gusts.push_back({0.1, 0.2, Vec3(0.0, 2.0, 0.0)});
  Disturbance f;
  f.value = Vec3(0.0, 0.0, -1.0);
  f.shape = Disturbance::Shape::Step;
  f.at = 0.14;
  Disturbance t;
  t.target = Disturbance::Target::Torque;
  t.value = Vec3(0.0, 0.0, 0.5);
  p.disturbances = {f, t};
  EnvironmentModel m(p, 0.05, 0);
  std::vector<Environment> e;
  for (int n = 0; n < 6; ++n) e.push_back(m.next());  // t = 0, 0.05, ..., 0.25
  EXPECT_EQ(m.steps(), 6);
  EXPECT_EQ(e[0].wind_W, Vec3(1.0, 0.0, 0.0));
  EXPECT_NEAR(e[3].wind_W.y(), 1.0, 1e-12);       // t = 0.15: the gust's quarter point
  EXPECT_NEAR(e[4].wind_W.y(), 2.0, 1e-12);       // t = 0.2: its peak
  EXPECT_EQ(e[2].force_W, Vec3::Zero());          // t = 0.1: before the step
  EXPECT_EQ(e[3].force_W, Vec3(0.0, 0.0, -1.0));  // t = 0.15: after it
  for (const Environment& x : e) EXPECT_EQ(x.torque_B, Vec3(0.0, 0.0, 0.5));
}

TEST(EnvironmentParams, ChecksNameWhatIsWrong) {
  EnvironmentParams p;
  EXPECT_FALSE(p.any());
  EXPECT_TRUE(p.check().empty());
  p.wind.gusts.push_back({-1.0, 0.0, Vec3::Zero()});
  DrydenParams d;
  d.airspeed = 0.0;
  p.wind.turbulence = d;
  const auto errors = p.check();
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0], "turbulence airspeed must be a finite number > 0");
  EXPECT_TRUE(p.any());
}

// Sample statistics of one component of a long turbulence record.
struct Stats {
  double variance;
  std::vector<double> correlation;  // at the lags asked, / variance
};

Stats stats(const std::vector<double>& x, const std::vector<int>& lags) {
  double var = 0.0;
  for (double v : x) var += v * v;  // the process has zero mean
  var /= static_cast<double>(x.size());
  Stats s{var, {}};
  for (int lag : lags) {
    double c = 0.0;
    for (std::size_t n = 0; n + lag < x.size(); ++n) c += x[n] * x[n + lag];
    s.correlation.push_back(c / static_cast<double>(x.size() - lag) / var);
  }
  return s;
}

TEST(Dryden, VarianceAndAutocorrelationAreTheSpecifications) {
  DrydenParams p;
  p.intensity = Vec3(1.5, 1.0, 0.5);
  p.length_scale = Vec3(2.0, 1.5, 1.0);
  p.airspeed = 2.0;  // T = (1, 0.75, 0.5) s
  const double dt = 0.02;
  DrydenTurbulence turbulence(p, dt, 7, 0);
  const int n = 1'000'000;  // 20 000 s: 10 000 correlation times of u
  std::vector<double> c[3];
  for (auto& v : c) v.reserve(n);
  for (int k = 0; k < n; ++k) {
    const Vec3 g = turbulence.next();
    for (int i = 0; i < 3; ++i) c[i].push_back(g[i]);
  }
  const Vec3 T = p.time_scale();
  for (int i = 0; i < 3; ++i) {
    // Lags of T/2, T and 2T (in samples).
    const std::vector<int> lags = {static_cast<int>(std::lround(0.5 * T[i] / dt)),
                                   static_cast<int>(std::lround(T[i] / dt)),
                                   static_cast<int>(std::lround(2.0 * T[i] / dt))};
    const Stats s = stats(c[i], lags);
    // About 10 000 independent stretches: the variance's standard error is ~1 %, the
    // correlations' ~0.01; the bounds are 5 and 4 of them.
    EXPECT_NEAR(s.variance / (p.intensity[i] * p.intensity[i]), 1.0, 0.05) << "component " << i;
    for (std::size_t l = 0; l < lags.size(); ++l) {
      const double tau = lags[l] * dt / T[i];  // in units of T
      // R_u = exp(-tau) (first order); R_v = R_w = exp(-tau) (1 - tau / 2) (MIL-F-8785C).
      const double expected = i == 0 ? std::exp(-tau) : std::exp(-tau) * (1.0 - tau / 2.0);
      EXPECT_NEAR(s.correlation[l], expected, 0.04) << "component " << i << ", lag " << tau;
    }
  }
}

TEST(Dryden, TheStatisticsHoldAtCoarseStepsToo) {
  // Discretised exactly, the samples have the variance and one-step correlation of the
  // continuous process at any dt/T: at 0.05, 0.2 and 0.5 (an Euler step's noise gain is 2 %
  // off at 0.04 and 25 % at 0.5). R_u(dt) = exp(-r), R_v(dt) = exp(-r)(1 - r/2), r = dt/T.
  DrydenParams p;
  p.intensity = Vec3(1.0, 2.0, 0.5);
  p.length_scale = Vec3(4.0, 4.0, 4.0);
  p.airspeed = 2.0;  // T = 2 s
  for (const double r : {0.05, 0.2, 0.5}) {
    DrydenTurbulence turbulence(p, r * 2.0, 11, 0);
    const int n = 400'000;  // r n / 2 ... 100 000 correlation times
    std::vector<double> c[3];
    for (int k = 0; k < n; ++k) {
      const Vec3 g = turbulence.next();
      for (int i = 0; i < 3; ++i) c[i].push_back(g[i]);
    }
    for (int i = 0; i < 3; ++i) {
      const Stats st = stats(c[i], {1});
      EXPECT_NEAR(st.variance / (p.intensity[i] * p.intensity[i]), 1.0, 0.05)
          << "dt/T " << r << ", component " << i;
      const double expected = i == 0 ? std::exp(-r) : std::exp(-r) * (1.0 - r / 2.0);
      EXPECT_NEAR(st.correlation[0], expected, 0.02) << "dt/T " << r << ", component " << i;
    }
  }
}

TEST(Dryden, UIsAlongTheMeanWindAndVAcrossIt) {
  // The mean wind along +y_W: u (the only turbulence here) blows along y_W, none along x_W.
  EnvironmentParams p;
  p.wind.mean_W = Vec3(0.0, 3.0, 0.0);
  DrydenParams d;
  d.intensity = Vec3(1.5, 0.0, 0.0);
  d.length_scale = Vec3(2.0, 2.0, 2.0);  // T = 0.4 s: 200 s are 500 of them
  p.wind.turbulence = d;
  EnvironmentModel model(p, 0.01, 0);
  double sum_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Environment e = model.next();
    EXPECT_EQ(e.wind_W.x(), 0.0);
    sum_sq += (e.wind_W.y() - 3.0) * (e.wind_W.y() - 3.0);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 1.5, 0.1);
}

TEST(Dryden, TheSameSeedAndStreamRepeatAndOthersDiffer) {
  DrydenParams p;
  p.intensity = Vec3(1.0, 1.0, 1.0);
  DrydenTurbulence a(p, 0.01, 3, 5), b(p, 0.01, 3, 5), other_vehicle(p, 0.01, 3, 6),
      other_seed(p, 0.01, 4, 5);
  double same = 0.0, dv = 0.0, ds = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vec3 x = a.next();
    same += (x - b.next()).norm();
    dv += (x - other_vehicle.next()).norm();
    ds += (x - other_seed.next()).norm();
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(dv, 100.0);  // unrelated streams: differences of the order of sigma per sample
  EXPECT_GT(ds, 100.0);
}

TEST(Dryden, ZeroIntensityIsStillAir) {
  DrydenParams p;  // intensity 0
  DrydenTurbulence t(p, 0.001, 1, 0);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(t.next(), Vec3::Zero());
}

}  // namespace
}  // namespace quad
