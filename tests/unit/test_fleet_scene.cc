// The fleet's 3D scene for Foxglove (quad/monitor/fleet_scene.h): what a FrameTransform says
// (read the way Foxglove reads it: {x, y, z, w}, w the scalar part, rotating the child's
// vectors into the parent), how often it comes, how a vehicle is drawn at its arm length, when
// it is redrawn, and that the messages and the JSON Schemas they are written against agree.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "quad/monitor/fleet_scene.h"

namespace quad::monitor {
namespace {

using json = nlohmann::json;

// v rotated by the unit quaternion {x, y, z, w}: v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
// (written here apart from the project's own quaternion code).
Vec3 rotate(const json& q, const Vec3& v) {
  const Vec3 u(q["x"], q["y"], q["z"]);
  const double w = q["w"];
  return v + 2.0 * w * u.cross(v) + 2.0 * u.cross(u.cross(v));
}

// A yaw of `deg` degrees as the truth carries it (scalar first: eta, eps).
Quat yaw(double deg) {
  Quat q;
  q.eta = std::cos(deg * M_PI / 360.0);
  q.eps = Vec3(0, 0, std::sin(deg * M_PI / 360.0));
  return q;
}

TEST(FleetScene, AFrameTransformPlacesTheBodyFrameInTheWorldAsTheTruthHasIt) {
  const json f =
      json::parse(frame_transform_json(3, 1'234'567'890'123ULL, Vec3(1.5, -2, 3.25), yaw(90)));
  EXPECT_EQ(f["parent_frame_id"], "world");
  EXPECT_EQ(f["child_frame_id"], "vehicle_3");
  EXPECT_EQ(f["timestamp"]["sec"], 1234);
  EXPECT_EQ(f["timestamp"]["nsec"], 567'890'123);
  EXPECT_EQ(f["translation"]["x"], 1.5);
  EXPECT_EQ(f["translation"]["y"], -2.0);
  EXPECT_EQ(f["translation"]["z"], 3.25);
  // Yawed 90 degrees left, the vehicle's nose (body x) points along world y, its left side
  // (body y) along world -x; a conjugated or reordered quaternion turns it the other way.
  const Vec3 nose = rotate(f["rotation"], Vec3::UnitX());
  const Vec3 left = rotate(f["rotation"], Vec3::UnitY());
  EXPECT_NEAR((nose - Vec3::UnitY()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((left + Vec3::UnitX()).norm(), 0.0, 1e-15);
  // Pitched 30 degrees nose down (a rotation about body y by +30 deg): the nose goes below
  // the horizon, z = -sin(30 deg).
  Quat pitch;
  pitch.eta = std::cos(M_PI / 12);
  pitch.eps = Vec3(0, std::sin(M_PI / 12), 0);
  const json g = json::parse(frame_transform_json(0, 0, Vec3::Zero(), pitch));
  EXPECT_NEAR(rotate(g["rotation"], Vec3::UnitX()).z(), -0.5, 1e-15);
}

// A vehicle hovering at (1, 2, 3) with its reference there, its truth at 1 kHz.
struct Hover {
  FleetScene scene;
  std::vector<FleetScene::Message> out;
  explicit Hover(double arm = 0.25) {
    VehicleLook look;
    look.arm_length = arm;
    look.trajectory.centre_W = Vec3(1, 2, 3);
    look.duration = 10.0;
    scene.add_vehicle(7, look);
  }
  void truth(double t, const Vec3& p, const Vec3& v = Vec3::Zero()) {
    scene.truth(7, t, static_cast<std::uint64_t>(std::llround(t * 1e9)), p, v, Quat{},
                [&](const FleetScene::Message& m) { out.push_back(m); });
  }
  std::vector<json> on(const char* topic) const {
    std::vector<json> r;
    for (const auto& m : out)
      if (std::string(m.topic) == topic) r.push_back(json::parse(m.json));
    return r;
  }
};

TEST(FleetScene, AVehiclesPoseComesOncePerFramePeriodOfItsSampleTime) {
  Hover h;  // 30 Hz by default
  for (int k = 0; k < 1000; ++k) h.truth(k * 1e-3, Vec3(1, 2, 3));
  // Slots 0, 1/30, ..., 29/30 s within [0, 0.999]: 30 transforms, the first at t = 0 and the
  // one of slot 1 at the first step past 1/30 s, 34 ms.
  const auto frames = h.on(kSceneTransforms);
  ASSERT_EQ(frames.size(), 30u);
  EXPECT_EQ(frames[0]["timestamp"]["nsec"], 0);
  EXPECT_EQ(frames[1]["timestamp"]["nsec"], 34'000'000);
}

TEST(FleetScene, AVehicleIsDrawnAtItsArmLengthWithItsReferenceLine) {
  Hover h(0.25);
  h.truth(0.0, Vec3(1, 2, 3));
  const auto updates = h.on(kSceneEntities);
  ASSERT_EQ(updates.size(), 1u);
  const json& body = updates[0]["entities"][0];
  EXPECT_EQ(body["id"], "vehicle_7");
  EXPECT_EQ(body["frame_id"], "vehicle_7");
  EXPECT_EQ(body["frame_locked"], true);
  EXPECT_EQ(body["metadata"][0]["value"], "flying");
  // A hub and two arms 2 l long; four rotor discs at (+-a, +-a), a = l / sqrt(2) = 0.1768 m.
  ASSERT_EQ(body["cubes"].size(), 3u);
  EXPECT_DOUBLE_EQ(body["cubes"][1]["size"]["x"].get<double>(), 0.5);
  ASSERT_EQ(body["cylinders"].size(), 4u);
  for (const json& c : body["cylinders"]) {
    EXPECT_NEAR(std::abs(c["pose"]["position"]["x"].get<double>()), 0.25 / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(std::abs(c["pose"]["position"]["y"].get<double>()), 0.25 / std::sqrt(2.0), 1e-15);
  }
  const json& reference = updates[0]["entities"][1];
  EXPECT_EQ(reference["id"], "vehicle_7/reference");
  EXPECT_EQ(reference["frame_id"], "world");
  const json& points = reference["lines"][0]["points"];
  ASSERT_EQ(points.size(), 400u);
  EXPECT_EQ(points[399]["z"], 3.0);  // a hover's line is its point
}

TEST(FleetScene, AVehicleIsRedrawnWhenItsStateChangesAndOnlyThen) {
  Hover h;
  const auto emit = [&](const FleetScene::Message& m) { h.out.push_back(m); };
  h.truth(0.0, Vec3(1, 2, 3));
  h.scene.set_failsafe(7, true, 1, emit);
  h.scene.set_failsafe(7, true, 2, emit);  // no change: nothing
  h.truth(0.001, Vec3(1, 2, 3));
  h.scene.set_failsafe(7, false, 3, emit);
  const auto updates = h.on(kSceneEntities);
  ASSERT_EQ(updates.size(), 3u);
  EXPECT_EQ(updates[1]["entities"][0]["metadata"][0]["value"], "failsafe");
  EXPECT_EQ(updates[2]["entities"][0]["metadata"][0]["value"], "flying");
  EXPECT_NE(updates[0]["entities"][0]["cubes"][0]["color"],
            updates[1]["entities"][0]["cubes"][0]["color"]);
}

TEST(FleetScene, AVehicleFarFromItsReferenceIsCrashedForGood) {
  Hover h;
  h.truth(0.0, Vec3(1, 2, 3));
  h.truth(0.001, Vec3(1, 2, 53.5));  // 50.5 m off, beyond the 50 m bound
  h.truth(0.002, Vec3(1, 2, 3));     // back: still crashed
  EXPECT_EQ(h.scene.state(7), VehicleState::Crashed);
  ASSERT_EQ(h.on(kSceneEntities).size(), 2u);
  EXPECT_EQ(h.on(kSceneEntities)[1]["entities"][0]["metadata"][0]["value"], "crashed");
}

TEST(FleetScene, AFrozenPositionIsACrashOnlyWhileTheVehicleShouldMove) {
  Hover rest;  // hovering: v ~ 1e-13 m/s, p the same to the bit
  rest.truth(0.0, Vec3(1, 2, 3), Vec3(1e-13, 0, 0));
  rest.truth(0.001, Vec3(1, 2, 3), Vec3(1e-13, 0, 0));
  EXPECT_EQ(rest.scene.state(7), VehicleState::Flying);
  Hover held;  // the plant holds a crashed vehicle's state: 2 m/s, and p does not move
  held.truth(0.0, Vec3(1, 2, 3), Vec3(2, 0, 0));
  EXPECT_EQ(held.scene.state(7), VehicleState::Flying);
  held.truth(0.001, Vec3(1, 2, 3), Vec3(2, 0, 0));
  EXPECT_EQ(held.scene.state(7), VehicleState::Crashed);
}

// Every key of `message` is a property `schema` declares, recursively; `path` names it.
void expect_declared(const json& message, const json& schema, const std::string& path) {
  if (message.is_object()) {
    ASSERT_TRUE(schema.contains("properties")) << path << ": an object the schema has none of";
    for (const auto& [key, value] : message.items()) {
      ASSERT_TRUE(schema["properties"].contains(key)) << path << "." << key << ": not declared";
      expect_declared(value, schema["properties"][key], path + "." + key);
    }
    // and every property declared is written (Foxglove's readers take the schema's fields)
    for (const auto& [key, value] : schema["properties"].items())
      EXPECT_TRUE(message.contains(key)) << path << "." << key << ": declared, not written";
  } else if (message.is_array()) {
    for (const json& item : message) expect_declared(item, schema["items"], path + "[]");
  }
}

TEST(FleetScene, EveryMessageHoldsExactlyTheFieldsOfItsSchema) {
  Hover h;
  h.truth(0.0, Vec3(1, 2, 3));
  const json frame_schema = json::parse(frame_transform_schema());
  const json update_schema = json::parse(scene_update_schema());
  EXPECT_EQ(frame_schema["title"], "foxglove.FrameTransform");
  EXPECT_EQ(update_schema["title"], "foxglove.SceneUpdate");
  expect_declared(h.on(kSceneTransforms).at(0), frame_schema, "FrameTransform");
  expect_declared(h.on(kSceneEntities).at(0), update_schema, "SceneUpdate");
}

TEST(FleetScene, NumbersAreWrittenSoThatTheyReadBackToTheBit) {
  // 0.1 + 0.2 and its neighbours need 17 digits; 5e-324 is the least double.
  const Vec3 p(0.1 + 0.2, 5e-324, -1.0 / 3.0);
  const json f = json::parse(frame_transform_json(0, 0, p, Quat{}));
  EXPECT_EQ(f["translation"]["x"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(f["translation"]["y"].get<double>(), 5e-324);
  EXPECT_EQ(f["translation"]["z"].get<double>(), -1.0 / 3.0);
  const json e = json::parse(sample_errors_json(4, 2500, 10.0, 0.1 + 0.2, 1e-17, 2.5, 1.0 / 7.0));
  EXPECT_EQ(e["vehicle_id"], 4);
  EXPECT_EQ(e["step"], 2500);
  EXPECT_EQ(e["err_p"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(e["err_p_obs"].get<double>(), 1e-17);
  EXPECT_EQ(e["dq_eps"].get<double>(), 1.0 / 7.0);
  expect_declared(e, json::parse(sample_errors_schema()), "SampleErrors");
  // JSON has no NaN: a number that is not finite is null, and the line still parses.
  const json bad = json::parse(sample_errors_json(4, 1, 0.0, NAN, 0, 0, 0));
  EXPECT_TRUE(bad["err_p"].is_null());
}

}  // namespace
}  // namespace quad::monitor
