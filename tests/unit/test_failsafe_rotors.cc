// The real-time plant's failsafe through the rotors (PlantService -> PlantModel with rotors,
// quad/plant/rotors.h's allocation): from any tilt, about any axis, the vehicle levels and
// lands. Below the horizon the failsafe asks for no thrust and a levelling torque wider than
// the rotors' range; the allocation must still deliver the largest part of that torque.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/roles/plant_service.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// deploy/scenarios/rotors.yaml's rotors: forces 0.1 .. 4.9 N, a 30 ms motor lag.
RotorParams rotors_yaml() {
  RotorParams r;
  r.arm_length = 0.2;
  r.thrust_coefficient = 1.0e-5;
  r.torque_coefficient = 2.0e-7;
  r.time_constant = 0.03;
  r.speed_min = 100.0;
  r.speed_max = 700.0;
  return r;
}

double tilt_deg(const RigidBodyState& x) {
  const double c = (rotation(x.Q_WB) * z0()).dot(z0());
  return std::acos(std::min(1.0, std::max(-1.0, c))) * 180.0 / kPi;
}

struct Landing {
  RigidBodyState end;
  double worst_tilt_after_3s = 0.0;  // [deg]
  double lowest_z_levelling = 1e9;   // lowest altitude in the first 3 s [m]
  bool crashed = false;
};

// One command at t = 0, then silence: the failsafe takes the vehicle after 0.25 s, levels it
// for 1 s and descends at 0.5 m/s. 1 ms physics ticks for `seconds`.
Landing fly_failsafe(const Vec3& axis, double tilt, double start_z, double seconds) {
  RoleSetup s = paper_setup(Mode::Realtime);
  s.vehicles[0].rotors = rotors_yaml();
  s.vehicles[0].initial.p_W = Vec3(0.0, 0.0, start_z);
  const Vec3 a = axis.normalized();
  s.vehicles[0].initial.Q_WB = Quat{std::cos(tilt / 2), std::sin(tilt / 2) * a};
  PlantService plant(s, 96,
                     {[](const MeasurementSample&, const TruthSample&) {},
                      [](const PlantStatusSample&) {}, [](const Event&) {}, nullptr, nullptr});
  ActuatorSample hover;
  hover.stamp = {0, 0, 0.0};
  hover.thrust = 9.8;
  plant.on_actuator(hover, 0, 0);
  Landing l;
  const long ticks = std::lround(seconds * 1000);
  for (long i = 1; i <= ticks; ++i) {
    plant.physics_tick(i * kMs);
    const RigidBodyState& x = plant.state(0);
    if (i <= 3000) l.lowest_z_levelling = std::min(l.lowest_z_levelling, x.p_W.z());
    if (i > 3000) l.worst_tilt_after_3s = std::max(l.worst_tilt_after_3s, tilt_deg(x));
  }
  l.end = plant.state(0);
  l.crashed = plant.crashed_vehicles() > 0;
  return l;
}

struct TiltCase {
  const char* axis_name;
  Vec3 axis;
};

class FailsafeThroughRotors : public ::testing::TestWithParam<TiltCase> {};

TEST_P(FailsafeThroughRotors, LevelsAndLandsFromEveryTiltUpToUpsideDown) {
  // 30 m up: upside down the rotors' least collective (4 x 0.1 N) and, while the torque fills
  // the range, mid-range thrust push the vehicle down until it has turned past the horizon.
  for (const double deg : {0.0, 30.0, 60.0, 90.0, 100.0, 120.0, 150.0, 170.0, 179.0, 180.0}) {
    const Landing l = fly_failsafe(GetParam().axis, deg * kPi / 180.0, 30.0, 70.0);
    SCOPED_TRACE(std::string(GetParam().axis_name) + ", tilt " + std::to_string(deg) + " deg");
    EXPECT_FALSE(l.crashed);
    EXPECT_LT(l.worst_tilt_after_3s, 5.0);  // levelled within 3 s and kept level
    EXPECT_LT(tilt_deg(l.end), 0.5);
    EXPECT_GT(l.lowest_z_levelling, 5.0);      // the fall while turning over is bounded
    EXPECT_LT(std::abs(l.end.p_W.z()), 0.05);  // landed: 30 m at 0.5 m/s, then the flare
    // The failsafe holds no position: the horizontal speed gained while tilted stays, the
    // vertical is gone.
    EXPECT_LT(std::abs(l.end.v_W.z()), 0.02);
    EXPECT_LT(l.end.w_B.norm(), 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Axes, FailsafeThroughRotors,
    ::testing::Values(TiltCase{"roll", Vec3(1, 0, 0)}, TiltCase{"pitch", Vec3(0, 1, 0)},
                      TiltCase{"diagonal", Vec3(1, 1, 0)}, TiltCase{"oblique", Vec3(1, -2, 0.5)}),
    [](const auto& param_info) { return std::string(param_info.param.axis_name); });

}  // namespace
