// The launcher's plan (deploy/launcher/plan.h): which processes a run has, in which order,
// and what each waits for before the loop starts (startup.h): every endpoint matched with
// every process of the run that starts on time.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "plan.h"

using namespace quad::launch;

namespace {

std::vector<std::string> names(const std::vector<PlannedChild>& plan) {
  std::vector<std::string> out;
  for (const auto& p : plan) out.push_back(p.child.name);
  return out;
}

const Child& child(const std::vector<PlannedChild>& plan, const std::string& name) {
  for (const auto& p : plan)
    if (p.child.name == name) return p.child;
  throw std::runtime_error("no child " + name);
}

bool has(const Child& c, const std::string& arg) {
  return std::find(c.argv.begin(), c.argv.end(), arg) != c.argv.end();
}

// The value after `flag` in the child's arguments.
std::string after(const Child& c, const std::string& flag) {
  auto it = std::find(c.argv.begin(), c.argv.end(), flag);
  return it == c.argv.end() || it + 1 == c.argv.end() ? "" : *(it + 1);
}

PlanOptions options() {
  PlanOptions o;
  o.scenario = "s.yaml";
  o.bin_dir = "/opt/quad/bin";
  o.out_dir = "/tmp/run";
  o.per_process = 2;
  return o;
}

}  // namespace

TEST(Plan, StartsTheRecorderThenTheServicesThenThePlants) {
  const auto plan = plan_run(options(), {0, 1, 2, 3});
  const std::vector<std::string> want{"recorder",   "observer-0", "position-0",
                                      "attitude-0", "observer-1", "position-1",
                                      "attitude-1", "plant-0",    "plant-1"};
  EXPECT_EQ(names(plan), want);
  EXPECT_EQ(after(child(plan, "plant-1"), "--vehicles"), "2,3");
  EXPECT_EQ(child(plan, "observer-1").argv[0], "/opt/quad/bin/quad_observer");
  EXPECT_EQ(child(plan, "plant-1").log, "/tmp/run/logs/plant-1.log");
}

TEST(Plan, EachProcessWaitsForEveryProcessOfTheRolesItTalksTo) {
  const auto plan = plan_run(options(), {0, 1, 2, 3});
  const Child& plant = child(plan, "plant-0");
  // measurement is read by 2 observers + 2 attitude controllers; actuator written by 2.
  EXPECT_TRUE(has(plant, "--expect=measurement=4"));
  EXPECT_TRUE(has(plant, "--expect=actuator=2"));
  EXPECT_TRUE(has(plant, "--expect=record_truth=1"));
  EXPECT_TRUE(has(plant, "--expect=record_measurement=1"));
  EXPECT_TRUE(has(child(plan, "recorder"), "--expect=record_measurement=2"));  // 2 plants
  // Ready: 2 observers + 2 position + 2 attitude controllers + the recorder.
  EXPECT_EQ(after(plant, "--expect-ready"), "7");
  EXPECT_TRUE(has(child(plan, "attitude-0"), "--expect=actuator=4"));  // 2 plants + 2 observers
  EXPECT_TRUE(has(child(plan, "position-0"), "--expect=mission=1"));
}

TEST(Plan, ARoleStartedLateIsNotWaitedFor) {
  PlanOptions o = options();
  o.start_delay[quad::Role::Position] = 3.0;
  const auto plan = plan_run(o, {0, 1});
  EXPECT_TRUE(has(child(plan, "observer-0"), "--expect=estimate=0"));
  EXPECT_EQ(after(child(plan, "plant-0"), "--expect-ready"), "3");  // 1 + 1 + recorder
  EXPECT_DOUBLE_EQ(child(plan, "position-0").start_delay_s, 3.0);
}

TEST(Plan, AHotStandbyIsASecondAttitudeControllerOnUdpBothCounted) {
  PlanOptions o = options();
  o.standby = true;
  o.mode = "realtime";
  const auto plan = plan_run(o, {0, 1});
  const Child& standby = child(plan, "attitude-standby-0");
  EXPECT_TRUE(has(standby, "--standby"));
  EXPECT_TRUE(has(standby, "--udp-only"));
  EXPECT_TRUE(has(child(plan, "attitude-0"), "--udp-only"));
  EXPECT_FALSE(has(child(plan, "attitude-0"), "--standby"));
  EXPECT_EQ(after(child(plan, "plant-0"), "--expect-ready"), "5");  // 1 + 1 + 2 + the recorder
}

TEST(Plan, WithRespawnTheRestartableProcessesRunOnUdpOnlyThePlantAndRecorderNot) {
  PlanOptions o = options();
  o.respawn = true;
  o.mode = "realtime";
  const auto plan = plan_run(o, {0, 1});
  for (const char* name : {"observer-0", "position-0", "attitude-0"})
    EXPECT_TRUE(has(child(plan, name), "--udp-only")) << name;
  EXPECT_FALSE(has(child(plan, "plant-0"), "--udp-only"));
  EXPECT_FALSE(has(child(plan, "recorder"), "--udp-only"));
  const auto plain = plan_run(options(), {0, 1});  // without --respawn: shared memory
  EXPECT_FALSE(has(child(plain, "observer-0"), "--udp-only"));
}

TEST(Plan, ThePlantRunsTenPrioritiesAboveTheServicesAndTheRecorderAtNone) {
  PlanOptions o = options();
  o.rt_priority = 20;
  const auto plan = plan_run(o, {0});
  EXPECT_EQ(after(child(plan, "plant-0"), "--rt-priority"), "30");
  EXPECT_EQ(after(child(plan, "observer-0"), "--rt-priority"), "20");
  EXPECT_EQ(after(child(plan, "recorder"), "--rt-priority"), "0");
}

TEST(Plan, WithoutARecorderNobodyWaitsForOneAndNoRoleWritesTheRecordingFeeds) {
  PlanOptions o = options();
  o.no_recorder = true;
  const auto plan = plan_run(o, {0});
  EXPECT_EQ(names(plan).front(), "observer-0");
  for (const char* name : {"plant-0", "observer-0", "position-0", "attitude-0"}) {
    const auto& c = child(plan, name);
    EXPECT_TRUE(has(c, "--no-record-feeds")) << name;
    for (const std::string& a : c.argv)
      EXPECT_NE(a.rfind("--expect=record_", 0), 0u) << name << ": " << a;
  }
  EXPECT_EQ(after(child(plan, "plant-0"), "--expect-ready"), "3");
  // With the recorder, every role feeds it.
  const auto recorded = plan_run(options(), {0});
  EXPECT_FALSE(has(child(recorded, "plant-0"), "--no-record-feeds"));
  EXPECT_TRUE(has(child(recorded, "plant-0"), "--expect=record_truth=1"));
}
