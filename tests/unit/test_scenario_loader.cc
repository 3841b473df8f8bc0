// Scenario files: paper.yaml is the paper's Section 5, and each kind of bad file gets one
// error naming the file, the line, the key and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "quad/scenario/scenario_loader.h"

namespace quad {
namespace {

const char* kGood = R"(name: t
dt: 0.001
duration: 1.0
vehicles:
  - id: 3
    mass: 1.0
    inertia: [0.01, 0.05, 0.05]
    initial:
      position: [2.5, 2.5, 0.0]
      attitude: [1, 0, 0, 0]
    gains:
      K1: [4, 3, 15]
      K2: [5, 3.5, 8]
      L1: [10, 15, 16]
      L2: [16, 36, 60]
      K_xi: [3, 3, 3]
      k_eps: 2
      Gamma: [0.02, 0.02, 0.01]
      lambda: 5
    trajectory:
      type: paper
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

// Parses `text` and returns the error message ("" when it loads).
std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, PaperFileIsTheSection5Scenario) {
  const Scenario s = load_scenario(QUAD_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  ASSERT_EQ(s.vehicles.size(), 1u);
  const VehicleConfig& v = s.vehicles[0];
  EXPECT_EQ(s.dt, 0.001);
  EXPECT_EQ(s.duration, 40.0);
  EXPECT_EQ(s.steps(), 40000);
  EXPECT_EQ(v.plant.mass, 1.0);
  EXPECT_EQ(v.plant.inertia, Vec3(0.01, 0.05, 0.05));
  EXPECT_EQ(v.initial.p_W, Vec3(2.5, 2.5, 0.0));
  // Q(0) = {0.8924, (0, 0.2588, 0.3696)} has norm 0.99998; normalised on load.
  const double n = std::sqrt(0.8924 * 0.8924 + 0.2588 * 0.2588 + 0.3696 * 0.3696);
  EXPECT_NEAR(v.initial.Q_WB.eta, 0.8924 / n, 1e-15);
  EXPECT_NEAR(v.initial.Q_WB.norm(), 1.0, 1e-15);
  EXPECT_EQ(v.observer_initial.p_hat_W, Vec3::Zero());
  EXPECT_EQ(v.attitude_initial.theta_hat, Vec3::Zero());
  EXPECT_EQ(Mat3(v.position.K1), Mat3(Vec3(4, 3, 15).asDiagonal()));
  EXPECT_EQ(Mat3(v.position.K2), Mat3(Vec3(5, 3.5, 8).asDiagonal()));
  EXPECT_EQ(Mat3(v.observer.L1), Mat3(Vec3(10, 15, 16).asDiagonal()));
  EXPECT_EQ(Mat3(v.observer.L2), Mat3(Vec3(16, 36, 60).asDiagonal()));
  EXPECT_EQ(Mat3(v.attitude.K_xi), Mat3(Vec3(3, 3, 3).asDiagonal()));
  EXPECT_EQ(v.attitude.k_eps, 2.0);
  EXPECT_EQ(Mat3(v.attitude.Gamma), Mat3(Vec3(0.02, 0.02, 0.01).asDiagonal()));
  EXPECT_EQ(v.position.lambda, 5.0);
  EXPECT_EQ(v.position.reading, FilterReading::Cutoff);
  EXPECT_EQ(v.position.limits.tilt_max, 0.0);
  EXPECT_EQ(v.trajectory.kind, TrajectoryKind::Circle);
  EXPECT_EQ(v.trajectory.radius_x, 3.0);
  EXPECT_EQ(v.trajectory.period, 40.0);
  EXPECT_EQ(v.trajectory.z_amplitude, 0.5);
}

TEST(ScenarioLoader, RotorsLoadOnlyWhereAsked) {
  EXPECT_FALSE(load_scenario(QUAD_SOURCE_DIR "/deploy/scenarios/paper.yaml").vehicles[0].rotors);
  const Scenario s = load_scenario(QUAD_SOURCE_DIR "/deploy/scenarios/rotors.yaml");
  ASSERT_TRUE(s.vehicles[0].rotors);
  const RotorParams& r = *s.vehicles[0].rotors;
  EXPECT_EQ(r.arm_length, 0.2);
  EXPECT_EQ(r.thrust_coefficient, 1e-5);
  EXPECT_EQ(r.torque_coefficient, 2e-7);
  EXPECT_EQ(r.time_constant, 0.03);
  EXPECT_EQ(r.speed_min, 100.0);
  EXPECT_EQ(r.speed_max, 700.0);
}

TEST(ScenarioLoader, MinimalFileLoadsWithDocumentedDefaults) {
  const Scenario s = parse_scenario(kGood, "good.yaml");
  EXPECT_EQ(s.vehicles[0].id, 3);
  EXPECT_EQ(s.vehicles[0].initial.v_W, Vec3::Zero());
  EXPECT_EQ(s.vehicles[0].observer.mass, 1.0);  // controller mass defaults to the plant's
  EXPECT_EQ(s.realtime.lateness_bound_s, 0.0);  // 0: half the inner loop's delay margin
}

TEST(ScenarioLoader, VehicleDefaultsAreMergedUnderEachVehicle) {
  // Maps merge key by key (vehicle 1 overrides only mass and the trajectory).
  const char* text = R"(dt: 0.001
duration: 1.0
vehicle_defaults:
  mass: 2.0
  inertia: [0.01, 0.05, 0.05]
  initial: {position: [0, 0, 0], attitude: [1, 0, 0, 0]}
  gains: {K1: [4, 3, 15], K2: [5, 3.5, 8], L1: [10, 15, 16], L2: [16, 36, 60],
          K_xi: [3, 3, 3], k_eps: 2, Gamma: [0.02, 0.02, 0.01], lambda: 5}
  trajectory: {type: paper, phase_deg: 90}
vehicles:
  - id: 0
  - id: 1
    mass: 1.5
    initial: {position: [1, 1, 0]}
    trajectory: {type: hover, centre: [1, 2, 3]}
)";
  const Scenario s = parse_scenario(text, "merged.yaml");
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].plant.mass, 2.0);
  EXPECT_EQ(s.vehicles[1].plant.mass, 1.5);
  EXPECT_EQ(s.vehicles[1].initial.p_W, Vec3(1, 1, 0));
  EXPECT_EQ(s.vehicles[1].initial.Q_WB.eta, 1.0);  // kept from the defaults
  EXPECT_EQ(s.vehicles[0].trajectory.kind, TrajectoryKind::Circle);
  EXPECT_NEAR(s.vehicles[0].trajectory.phase, M_PI / 2, 1e-15);
  EXPECT_EQ(s.vehicles[1].trajectory.kind, TrajectoryKind::Hover);
  EXPECT_EQ(s.vehicles[1].trajectory.centre_W, Vec3(1, 2, 3));
}

TEST(ScenarioLoader, AKeyInVehicleDefaultsIsCheckedAtItsOwnLine) {
  const char* text = R"(dt: 0.001
duration: 1.0
vehicle_defaults:
  mass: 1.0
  inertia: [0.01, 0.05, 0.05]
  initial: {position: [0, 0, 0], attitude: [1, 0, 0, 0], spin: 3}
vehicles:
  - id: 0
)";
  EXPECT_EQ(error_of(text),
            "bad.yaml:6: vehicles[0].initial.spin: unknown key (allowed: "
            "angular_velocity, attitude, position, velocity)");
}

struct BadCase {
  const char* what;
  std::string text;
  const char* expected;  // regex the message must match
};

// A "billion laughs" file: 9 levels of 10 aliases each expand to 10^9 nodes in a few lines.
std::string alias_bomb() {
  std::string t = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'i'; ++c) {
    t += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) t += std::string(i ? ", *" : "*") + static_cast<char>(c - 1);
    t += "]\n";
  }
  return t;
}

std::vector<BadCase> bad_cases() {
  const std::string g = kGood;
  return {
      {"gain not positive definite", replace(g, "K1: [4, 3, 15]", "K1: [4, -3, 15]"),
       R"(^bad\.yaml:12: vehicles\[0\]\.gains\.K1: must be symmetric positive definite$)"},
      {"gain not symmetric",
       replace(g, "K2: [5, 3.5, 8]", "K2: [[5, 1, 0], [0, 3.5, 0], [0, 0, 8]]"),
       R"(^bad\.yaml:13: vehicles\[0\]\.gains\.K2: must be symmetric positive definite$)"},
      {"zero mass", replace(g, "mass: 1.0", "mass: 0"),
       R"(^bad\.yaml:6: vehicles\[0\]\.mass: must be > 0$)"},
      {"negative inertia", replace(g, "[0.01, 0.05, 0.05]", "[0.01, -0.05, 0.05]"),
       R"(^bad\.yaml:7: vehicles\[0\]\.inertia: must be 3 numbers > 0 \(diag J\)$)"},
      {"zero dt", replace(g, "dt: 0.001", "dt: 0"), R"(^bad\.yaml:2: dt: must be > 0$)"},
      {"negative dt", replace(g, "dt: 0.001", "dt: -0.001"), R"(^bad\.yaml:2: dt: must be > 0$)"},
      {"not a number", replace(g, "k_eps: 2", "k_eps: two"),
       R"(^bad\.yaml:17: vehicles\[0\]\.gains\.k_eps: must be a number, got 'two'$)"},
      {"infinite number", replace(g, "lambda: 5", "lambda: .inf"),
       R"(^bad\.yaml:19: vehicles\[0\]\.gains\.lambda: must be a finite number$)"},
      {"NaN", replace(g, "position: [2.5, 2.5, 0.0]", "position: [2.5, .nan, 0.0]"),
       R"(^bad\.yaml:9: vehicles\[0\]\.initial\.position\[1\]: must be a finite number$)"},
      {"unknown top-level key", replace(g, "duration: 1.0", "duration: 1.0\nduartion: 2"),
       R"(^bad\.yaml:4: duartion: unknown key \(allowed: .*\)$)"},
      {"unknown vehicle key", replace(g, "    mass: 1.0", "    mass: 1.0\n    mas: 2"),
       R"(^bad\.yaml:7: vehicles\[0\]\.mas: unknown key .*$)"},
      {"unknown gain", replace(g, "k_eps: 2", "k_eps: 2\n      K3: [1, 1, 1]"),
       R"(^bad\.yaml:18: vehicles\[0\]\.gains\.K3: unknown key .*$)"},
      {"missing gain", replace(g, "      lambda: 5\n", ""),
       R"(^bad\.yaml:\d+: vehicles\[0\]\.gains: missing required key 'lambda'$)"},
      {"missing dt", replace(g, "dt: 0.001\n", ""),
       R"(^bad\.yaml:\d+: \(top level\): missing required key 'dt'$)"},
      {"wrong vector length", replace(g, "position: [2.5, 2.5, 0.0]", "position: [2.5, 2.5]"),
       R"(^bad\.yaml:9: vehicles\[0\]\.initial\.position: must be a list of 3 numbers$)"},
      {"non-unit quaternion", replace(g, "attitude: [1, 0, 0, 0]", "attitude: [1, 0.5, 0, 0]"),
       R"(^bad\.yaml:10: vehicles\[0\]\.initial\.attitude: must be a unit quaternion .*$)"},
      {"unknown trajectory", replace(g, "type: paper", "type: spiral"),
       R"(^bad\.yaml:21: vehicles\[0\]\.trajectory\.type: unknown trajectory type 'spiral' .*$)"},
      {"unknown filter reading", replace(g, "lambda: 5", "lambda: 5\n      filter: bandpass"),
       R"(^bad\.yaml:20: vehicles\[0\]\.gains\.filter: must be 'cutoff' or 'time_constant', got 'bandpass'$)"},
      {"duplicate id", g + "  - id: 3\n", R"(^bad\.yaml:\d+: vehicles\[1\].*)"},
      // yaml-cpp keeps both entries of a repeated key and reads the first.
      {"duplicate top-level key", replace(g, "duration: 1.0", "duration: 1.0\nduration: 2.0"),
       R"(^bad\.yaml:4: key 'duration' given twice \(lines 3 and 4\)$)"},
      {"duplicate gain", replace(g, "k_eps: 2", "k_eps: 2\n      k_eps: 3"),
       R"(^bad\.yaml:18: key 'k_eps' given twice \(lines 17 and 18\)$)"},
      {"id beyond its bound", replace(g, "id: 3", "id: 2000000000"),
       R"(^bad\.yaml:5: vehicles\[0\]\.id: must be a whole number in \[0, 1e9\]$)"},
      {"empty vehicle list", replace(g, g.substr(g.find("  - id")), "[]\n"),
       R"(^bad\.yaml:5: vehicles: must be a non-empty list of vehicles$)"},
      {"YAML syntax", replace(g, "K2: [5, 3.5, 8]", "K2: [5, 3.5, 8"),
       R"(^bad\.yaml:\d+: YAML syntax error: .*$)"},
      // Found by fuzz_scenario: a mapping as a key escaped as a yaml-cpp exception.
      {"mapping as a key", replace(g, "    mass: 1.0", "    {a: 1}: 2\n    mass: 1.0"),
       R"(^bad\.yaml:\d+: .*\(a value or key of the wrong kind\)$)"},
      {"trajectory radius beyond 1e4 m",
       replace(g, "type: paper",
               "type: circle\n      centre: [0, 0, 2]\n      radius: 1e300\n      period: 10"),
       R"(^bad\.yaml:\d+: vehicles\[0\]\.trajectory.*radius must be finite, >= 0 and <= 1e4 m$)"},
      {"tilt limit out of range",
       replace(g, "    trajectory:", "    limits: {tilt_max_deg: 200}\n    trajectory:"),
       R"(^bad\.yaml:20: vehicles\[0\]\.limits\.tilt_max_deg: must be in \(0, 180\) degrees$)"},
      {"thrust bounds inverted",
       replace(g, "    trajectory:", "    limits: {thrust_min: 5, thrust_max: 4}\n    trajectory:"),
       R"(^bad\.yaml:20: vehicles\[0\]\.limits: thrust_max must be greater than thrust_min$)"},
      {"rotors that cannot lift the vehicle",
       replace(g, "    trajectory:",
               "    rotors: {arm_length: 0.2, thrust_coefficient: 1e-5, torque_coefficient: 2e-7,"
               " time_constant: 0.03, speed_max: 400}\n    trajectory:"),
       R"(^bad\.yaml:20: vehicles\[0\]\.rotors: cannot lift the vehicle: 4 thrust_coefficient )"
       R"(speed_max\^2 = 6\.4\d* N is not above m g = 9\.8\d* N$)"},
      {"rotors without their time constant",
       replace(g, "    trajectory:",
               "    rotors: {arm_length: 0.2, thrust_coefficient: 1e-5, torque_coefficient: 2e-7,"
               " speed_max: 700}\n    trajectory:"),
       R"(^bad\.yaml:20: vehicles\[0\]\.rotors.*time_constant.*$)"},
      // RK4 on the lag: R(-3.33) = 2.3, so a 1 ms step on a 0.3 ms motor grows its error.
      {"a motor lag too short for the step",
       replace(g, "    trajectory:",
               "    rotors: {arm_length: 0.2, thrust_coefficient: 1e-5, torque_coefficient: 2e-7,"
               " time_constant: 0.0003, speed_max: 700}\n    trajectory:"),
       R"(^bad\.yaml:20: vehicles\[0\]\.rotors\.time_constant: the motor lag's time_constant )"
       R"(0\.0003 s is too short for dt = 0\.001 s: RK4 is unstable beyond a step of 2\.78529 )"
       R"(times it \(0\.000835588 s\)$)"},
      {"a linear drag too strong for the step",
       replace(g, "    trajectory:", "    drag: [0, 0, 5000]\n    trajectory:"),
       R"(^bad\.yaml:20: vehicles\[0\]\.drag: the drag's time constant mass / drag 0\.0002 s )"
       R"(is too short for dt = 0\.001 s: RK4 is unstable beyond a step of 2\.78529 times it )"
       R"(\(0\.000557059 s\)$)"},
      // A count beyond long's range: 1e19 s / 1 ms once rounded to a negative step count that
      // passed the check and flew "complete" with exit 0.
      {"a duration whose step count overflows", replace(g, "duration: 1.0", "duration: 1e19"),
       R"(^bad\.yaml:3: duration: more than 1e8 steps: dt too small\?$)"},
      {"a duration of more than 1e8 steps", replace(g, "duration: 1.0", "duration: 100000.001"),
       R"(^bad\.yaml:3: duration: more than 1e8 steps: dt too small\?$)"},
      {"an infinite duration", replace(g, "duration: 1.0", "duration: .inf"),
       R"(^bad\.yaml:3: duration: must be a finite number$)"},
      {"a NaN duration", replace(g, "duration: 1.0", "duration: .nan"),
       R"(^bad\.yaml:3: duration: must be a finite number$)"},
      {"a negative duration", replace(g, "duration: 1.0", "duration: -5"),
       R"(^bad\.yaml:3: duration: must be > 0$)"},
      {"a seed beyond its bound", replace(g, "duration: 1.0", "duration: 1.0\nseed: 1e30"),
       R"(^bad\.yaml:4: seed: must be a whole number in \[0, 1e9\]$)"},
      {"a negative seed", replace(g, "duration: 1.0", "duration: 1.0\nfault_seed: -1"),
       R"(^bad\.yaml:4: fault_seed: must be a whole number in \[0, 1e9\]$)"},
      {"real-time physics steps beyond 1e9",
       replace(g, "duration: 1.0",
               "duration: 90000\nrealtime: {physics_dt: 0.00001, control_dt: 0.00001}"),
       R"(^bad\.yaml:4: realtime\.physics_dt: more than 1e9 real-time physics steps over the )"
       R"(duration$)"},
      {"a lateness bound beyond 1 s",
       replace(g, "duration: 1.0", "duration: 1.0\nrealtime: {lateness_bound: 5}"),
       R"(^bad\.yaml:4: realtime\.lateness_bound: must be <= 1 s$)"},
      {"a lateness bound of 0",
       replace(g, "duration: 1.0", "duration: 1.0\nrealtime: {lateness_bound: 0}"),
       R"(^bad\.yaml:4: realtime\.lateness_bound: must be > 0$)"},
      {"nested aliases that expand beyond the bound", alias_bomb() + g,
       R"(^bad\.yaml:\d+: the document expands to more than 1000000 nodes \(nested aliases\?\): )"
       R"(refused$)"},
      {"nesting deeper than 64 levels", g + "name: " + std::string(70, '[') + std::string(70, ']'),
       R"(^bad\.yaml:\d+: nested deeper than 64 levels: refused$)"},
      {"not a mapping", "- 1\n- 2\n",
       R"(^bad\.yaml:1: \(top level\): a scenario must be a mapping.*$)"},
      {"fault on an unknown topic", g + "faults:\n  - {topic: truth, delay: 0.01}\n",
       R"(^bad\.yaml:23: faults\[0\]\.topic: 'truth' is not a loop topic with readers .*$)"},
      {"fault at a process that does not read the topic",
       g + "faults:\n  - {topic: estimate, reader: plant, delay: 0.01}\n",
       R"(^bad\.yaml:23: faults\[0\]\.reader: 'plant' does not read estimate$)"},
      {"fault on an unknown vehicle",
       g + "faults:\n  - {topic: actuator, vehicle: 7, delay: 0.01}\n",
       R"(^bad\.yaml:23: faults\[0\]\.vehicle: no vehicle 7 in the scenario$)"},
      {"loss beyond 1", g + "faults:\n  - {topic: actuator, loss: 1.5}\n",
       R"(^bad\.yaml:23: faults\[0\]: loss must be in \[0, 1\]$)"},
      {"burst that never ends",
       g + "faults:\n  - {topic: actuator, burst: {enter: 0.1, exit: 0}}\n",
       R"(^bad\.yaml:23: faults\[0\]: burst_exit must be > 0 .*$)"},
      {"two faults on one link",
       g + "faults:\n  - {topic: actuator, delay: 0.01}\n  - {topic: actuator, delay: 0.02}\n",
       R"(^bad\.yaml:24: faults\[1\]: a second fault on the same link .*$)"},
  };
}

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, GetsOneClearError) {
  const std::string msg = error_of(GetParam().text);
  EXPECT_TRUE(std::regex_match(msg, std::regex(GetParam().expected)))
      << GetParam().what << ": got \"" << msg << "\"";
}

INSTANTIATE_TEST_SUITE_P(Kinds, BadScenario, ::testing::ValuesIn(bad_cases()),
                         [](const auto& param_info) {
                           std::string n = param_info.param.what;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(ScenarioLoader, FaultsAndTheirSeedLoad) {
  const Scenario s =
      parse_scenario(std::string(kGood) +
                         "fault_seed: 7\nfaults:\n"
                         "  - {topic: measurement, reader: observer, vehicle: 3, delay: 0.02,\n"
                         "     jitter: 0.005, jitter_distribution: normal}\n"
                         "  - {topic: actuator, burst: {enter: 0.01, exit: 0.25}}\n",
                     "faults.yaml");
  EXPECT_EQ(s.fault_seed, 7u);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].reader, "observer");
  EXPECT_EQ(s.faults[0].vehicle, 3);
  EXPECT_DOUBLE_EQ(s.faults[0].fault.jitter_s, 0.005);
  EXPECT_EQ(s.faults[0].fault.jitter, LinkFault::Jitter::Normal);
  EXPECT_EQ(s.faults[1].vehicle, -1);  // every vehicle
  EXPECT_NEAR(s.faults[1].fault.mean_loss(), 0.01 / 0.26, 1e-12);
}

TEST(ScenarioLoader, MissingFileNamesThePath) {
  try {
    load_scenario("/nonexistent/dir/x.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/x.yaml: cannot open scenario file");
  }
}

}  // namespace
}  // namespace quad
