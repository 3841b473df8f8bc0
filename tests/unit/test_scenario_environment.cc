// The scenario's surroundings (services/scenario/src/scenario_environment.cc): `seed`, `wind`
// (top level for every vehicle, or a vehicle's own, which replaces it), `drag` and
// `disturbances` load as written, and each kind of mistake gets one error naming the file, the
// line, the key and the reason.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "quad/scenario/scenario_loader.h"
#include "scenario_text.h"

namespace quad {
namespace {

// Two vehicles; `top` goes before `vehicles:`, `own` into vehicle 1.
std::string scenario(const std::string& top, const std::string& own = "") {
  return "dt: 0.001\nduration: 1.0\n" + top + testing::kPaperVehicleDefaults +
         "vehicles:\n"
         "  - id: 0\n"
         "  - id: 1\n" +
         own;
}

std::string error_of(const std::string& text) { return testing::scenario_error(text, "env.yaml"); }

TEST(ScenarioEnvironment, WithoutAnyKeyTheAirIsStillAndTheSeedOne) {
  const Scenario s = parse_scenario(scenario(""), "env.yaml");
  EXPECT_EQ(s.seed, 1u);
  for (const VehicleConfig& v : s.vehicles) {
    EXPECT_FALSE(v.environment.any());
    EXPECT_EQ(v.plant.drag, Vec3::Zero());
    EXPECT_FALSE(has_surroundings(v));
  }
}

TEST(ScenarioEnvironment, TheScenariosWindBlowsOnEveryVehicleUnlessItHasItsOwn) {
  const Scenario s = parse_scenario(
      scenario("seed: 42\n"
               "wind:\n"
               "  mean: [2, 1, 0]\n"
               "  turbulence: {intensity: [1.5, 1.5, 0.8], length_scale: [15, 15, 2],"
               " airspeed: 3}\n"
               "  gusts:\n"
               "    - {start: 5, duration: 1.5, amplitude: [4, 0, 0]}\n",
               "    wind: {mean: [0, -3, 0]}\n"
               "    drag: [0.3, 0.3, 0.5]\n"
               "    disturbances:\n"
               "      - {force: [0, 0, -2], shape: step, at: 10}\n"
               "      - {torque: [0, 0, 0.005], shape: sine, frequency: 0.5, phase: 1}\n"
               "      - {force: [0.1, 0, 0]}\n"),
      "env.yaml");
  EXPECT_EQ(s.seed, 42u);
  const EnvironmentParams& a = s.vehicles[0].environment;
  EXPECT_EQ(a.seed, 42u);
  EXPECT_EQ(a.wind.mean_W, Vec3(2, 1, 0));
  ASSERT_TRUE(a.wind.turbulence);
  EXPECT_EQ(a.wind.turbulence->intensity, Vec3(1.5, 1.5, 0.8));
  EXPECT_EQ(a.wind.turbulence->length_scale, Vec3(15, 15, 2));
  EXPECT_EQ(a.wind.turbulence->airspeed, 3.0);
  ASSERT_EQ(a.wind.gusts.size(), 1u);
  EXPECT_EQ(a.wind.gusts[0].start, 5.0);
  EXPECT_EQ(a.wind.gusts[0].duration, 1.5);
  EXPECT_EQ(a.wind.gusts[0].amplitude_W, Vec3(4, 0, 0));
  EXPECT_TRUE(a.disturbances.empty());
  EXPECT_EQ(s.vehicles[0].plant.drag, Vec3::Zero());

  const VehicleConfig& b = s.vehicles[1];
  EXPECT_EQ(b.environment.wind.mean_W, Vec3(0, -3, 0));  // its own wind, whole
  EXPECT_FALSE(b.environment.wind.turbulence);
  EXPECT_TRUE(b.environment.wind.gusts.empty());
  EXPECT_EQ(b.plant.drag, Vec3(0.3, 0.3, 0.5));
  ASSERT_EQ(b.environment.disturbances.size(), 3u);
  const Disturbance& step = b.environment.disturbances[0];
  EXPECT_EQ(step.target, Disturbance::Target::Force);
  EXPECT_EQ(step.shape, Disturbance::Shape::Step);
  EXPECT_EQ(step.at, 10.0);
  EXPECT_EQ(step.value, Vec3(0, 0, -2));
  const Disturbance& sine = b.environment.disturbances[1];
  EXPECT_EQ(sine.target, Disturbance::Target::Torque);
  EXPECT_EQ(sine.shape, Disturbance::Shape::Sine);
  EXPECT_EQ(sine.frequency, 0.5);
  EXPECT_EQ(sine.phase, 1.0);
  EXPECT_EQ(b.environment.disturbances[2].shape, Disturbance::Shape::Constant);
}

TEST(ScenarioEnvironment, DragAloneGivesSurroundings) {
  const Scenario s = parse_scenario(scenario("", "    drag: [0.1, 0.1, 0.1]\n"), "env.yaml");
  EXPECT_FALSE(s.vehicles[1].environment.any());
  EXPECT_TRUE(has_surroundings(s.vehicles[1]));  // drag in still air still slows the vehicle
}

struct Bad {
  const char* what;
  std::string text;
  const char* expected;
};

TEST(ScenarioEnvironment, EachMistakeGetsOneClearError) {
  const Bad cases[] = {
      {"a negative seed", scenario("seed: -1\n"),
       R"(^env\.yaml:3: seed: must be a whole number in \[0, 1e9\]$)"},
      {"an unknown wind key", scenario("wind: {speed: 3}\n"),
       R"(^env\.yaml:3: wind\.speed: unknown key \(allowed: gusts, mean, turbulence\)$)"},
      {"turbulence without intensity", scenario("wind: {turbulence: {airspeed: 3}}\n"),
       R"(^env\.yaml:3: wind\.turbulence: missing required key 'intensity'$)"},
      {"a negative intensity", scenario("wind: {turbulence: {intensity: [1, -1, 1]}}\n"),
       R"(^env\.yaml:3: wind\.turbulence\.intensity: must be 3 numbers >= 0 .*$)"},
      {"a zero airspeed", scenario("wind: {turbulence: {intensity: [1, 1, 1], airspeed: 0}}\n"),
       R"(^env\.yaml:3: wind\.turbulence\.airspeed: must be > 0$)"},
      {"a gust of no duration",
       scenario("wind:\n  gusts:\n    - {start: 1, duration: 0, amplitude: [1, 0, 0]}\n"),
       R"(^env\.yaml:5: wind\.gusts\[0\]\.duration: must be > 0$)"},
      {"negative drag", scenario("", "    drag: [0.1, -0.1, 0.1]\n"),
       R"(^env\.yaml:\d+: vehicles\[1\]\.drag: must be 3 numbers >= 0 .*$)"},
      {"a disturbance with force and torque",
       scenario("", "    disturbances:\n      - {force: [1, 0, 0], torque: [0, 0, 1]}\n"),
       R"(^env\.yaml:\d+: vehicles\[1\]\.disturbances\[0\]: needs exactly one of 'force' and )"
       R"('torque'$)"},
      {"a step without its time",
       scenario("", "    disturbances:\n      - {force: [1, 0, 0], shape: step}\n"),
       R"(^env\.yaml:\d+: vehicles\[1\]\.disturbances\[0\]: missing required key 'at'$)"},
      {"an unknown shape",
       scenario("", "    disturbances:\n      - {force: [1, 0, 0], shape: square}\n"),
       R"(^env\.yaml:\d+: vehicles\[1\]\.disturbances\[0\]\.shape: must be 'constant', )"
       R"('step' or 'sine', got 'square'$)"},
      {"a frequency on a constant",
       scenario("", "    disturbances:\n      - {force: [1, 0, 0], frequency: 2}\n"),
       R"(^env\.yaml:\d+: vehicles\[1\]\.disturbances\[0\]\.frequency: only a sine )"
       R"(disturbance has 'frequency'$)"},
  };
  for (const Bad& b : cases) {
    const std::string msg = error_of(b.text);
    EXPECT_TRUE(std::regex_match(msg, std::regex(b.expected)))
        << b.what << ": got \"" << msg << "\"";
  }
}

}  // namespace
}  // namespace quad
