// quad_launch's options (deploy/launcher/launch_options.h): what they resolve to, the
// refusals before anything starts, the CPU placement and the arguments forwarded to the other
// hosts' launchers.
#include <gtest/gtest.h>

#include "launch_options.h"
#include "quad/runtime/service.h"

using namespace quad;
using namespace quad::launch;
using quad::dds::ConfigError;

namespace {

LaunchOptions paper() {
  LaunchOptions o;
  o.scenario_path = QUAD_SOURCE_DIR "/deploy/scenarios/paper.yaml";
  o.bin_dir = QUAD_BINARY_DIR "/bin";
  return o;
}

// The message of the ConfigError resolve throws ("" if none).
std::string refusal(const LaunchOptions& o) {
  try {
    resolve(o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(LaunchOptions, ResolveFillsTheDefaultsOfTheMode) {
  LaunchOptions o = paper();
  LaunchConfig c = resolve(o);
  EXPECT_EQ(c.mode, Mode::Lockstep);
  EXPECT_EQ(c.rt_priority, 0);
  EXPECT_DOUBLE_EQ(c.match_timeout, 60.0);
  EXPECT_EQ(c.startup_retries, 0);
  EXPECT_DOUBLE_EQ(c.start_stagger, 0.0);  // 0.5 s only with --security
  EXPECT_EQ(c.out_dir, std::filesystem::path("out") / c.scenario.name);
  EXPECT_EQ(c.vehicle_ids, std::vector<int>{0});
  EXPECT_TRUE(c.coordinator);
  o.mode = "realtime";
  c = resolve(o);
  EXPECT_EQ(c.rt_priority, 20);
}

TEST(LaunchOptions, RefusesWhatCannotRunNamingIt) {
  LaunchOptions o = paper();
  o.standby = true;
  EXPECT_NE(refusal(o).find("--standby needs -m realtime"), std::string::npos);
  o = paper();
  o.host = "a";
  EXPECT_NE(refusal(o).find("--host and --all need --deploy"), std::string::npos);
  o = paper();
  o.scenario_path.clear();
  EXPECT_NE(refusal(o).find("--scenario is required"), std::string::npos);
  o = paper();
  o.bin_dir = "/nonexistent";
  EXPECT_NE(refusal(o).find("/nonexistent/quad_plant: not found"), std::string::npos);
  o = paper();
  o.security = "/nonexistent";
  EXPECT_NE(refusal(o).find("no governance.smime"), std::string::npos);
}

TEST(LaunchOptions, StartDelaysAreRoleEqualsSeconds) {
  const auto d = parse_start_delays({"position=3", "recorder=0.5"});
  EXPECT_DOUBLE_EQ(d.at(quad::Role::Position), 3.0);
  EXPECT_DOUBLE_EQ(d.at(quad::Role::Recorder), 0.5);
  EXPECT_THROW(parse_start_delays({"pilot=3"}), ConfigError);
  EXPECT_THROW(parse_start_delays({"plant"}), ConfigError);
  EXPECT_THROW(parse_start_delays({"plant=soon"}), ConfigError);
}

TEST(LaunchOptions, StaggeredStartsAreTheStaggerApartInOrderSkippingAnOwnStartDelay) {
  std::vector<Child> cs(5);
  cs[2].start_delay_s = 3.0;                       // --start-delay: kept, and not counted
  EXPECT_DOUBLE_EQ(stagger_starts(cs, 0.5), 1.5);  // the last of four: 3 x 0.5 s
  EXPECT_DOUBLE_EQ(cs[0].start_delay_s, 0.0);
  EXPECT_DOUBLE_EQ(cs[1].start_delay_s, 0.5);
  EXPECT_DOUBLE_EQ(cs[2].start_delay_s, 3.0);
  EXPECT_DOUBLE_EQ(cs[3].start_delay_s, 1.0);
  EXPECT_DOUBLE_EQ(cs[4].start_delay_s, 1.5);
  std::vector<Child> none(3);
  EXPECT_DOUBLE_EQ(stagger_starts(none, 0.0), 0.0);  // no stagger: all at once
  for (const Child& c : none) EXPECT_DOUBLE_EQ(c.start_delay_s, 0.0);
}

TEST(LaunchOptions, PinsPlantAndAttitudeTogetherAndObserverAndPositionBeside) {
  std::vector<Child> cs(6);
  const char* roles[] = {"recorder", "observer", "position", "attitude", "plant", "plant"};
  for (int i = 0; i < 6; ++i) {
    cs[i].role = quad::parse_role(roles[i]).value();
    cs[i].name = std::string(roles[i]) + (i == 5 ? "-1" : "-0");
  }
  const std::string placed = pin_children(cs, {0, 0, 0, 0, 0, 1}, {0, 1, 2, 3});
  EXPECT_EQ(cs[0].cpu, -1);  // the recorder is never pinned
  EXPECT_EQ(cs[1].cpu, 1);
  EXPECT_EQ(cs[2].cpu, 1);
  EXPECT_EQ(cs[3].cpu, 0);
  EXPECT_EQ(cs[4].cpu, 0);
  EXPECT_EQ(cs[5].cpu, 2);  // group 1: CPUs 2 and 3
  EXPECT_EQ(placed, "observer-0@1, position-0@1, attitude-0@0, plant-0@0, plant-1@2");
  std::vector<Child> one(1);
  one[0].role = quad::Role::Plant;
  EXPECT_EQ(pin_children(one, {0}, {0}), "");  // one CPU: nothing to place
  EXPECT_EQ(one[0].cpu, -1);
}

TEST(LaunchOptions, TheOtherHostsGetTheseArgumentsWithAbsolutePathsAndWithoutTheirOwn) {
  const auto args =
      forwarded_arguments({"quad_launch", "--deploy", "d.yaml", "--host", "a", "--all", "--remote",
                           "ssh {address}", "--host=b", "-o", "out", "--timeout", "30"},
                          "/opt/bin/quad_launch");
  const std::vector<std::string> want{"/opt/bin/quad_launch",
                                      "--deploy",
                                      std::filesystem::absolute("d.yaml").string(),
                                      "-o",
                                      std::filesystem::absolute("out").string(),
                                      "--timeout",
                                      "30"};
  EXPECT_EQ(args, want);
}
