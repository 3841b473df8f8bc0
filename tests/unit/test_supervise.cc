// The launcher's supervision (deploy/launcher/supervise.h), with real child processes
// (/bin/sh): how a run ends on success, on a failure, on a timeout; the restarts the policy
// allows; the flight going on without its monitor or its primary attitude controller.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "supervise.h"

using namespace quad::launch;
namespace fs = std::filesystem;

namespace {

class Supervise : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("quad_supervise_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A child of `role` running the shell script `script`.
  Child sh(const std::string& role, const std::string& name, const std::string& script) {
    Child c;
    c.role = quad::parse_role(role).value();
    c.name = name;
    c.argv = {"/bin/sh", "-c", script};
    c.log = dir_ / (name + ".log");
    return c;
  }
  SuperviseResult run(std::vector<Child>& cs, SupervisePolicy p = {}) {
    return supervise(cs, p, [] {});
  }
  fs::path dir_;
};

}  // namespace

TEST_F(Supervise, ARunWhoseChildrenAllFinishCompletes) {
  std::vector<Child> cs{sh("recorder", "recorder", "sleep 0.2"),
                        sh("observer", "observer-0", "exit 0"), sh("plant", "plant-0", "exit 0")};
  const SuperviseResult r = run(cs);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_FALSE(r.monitor_failed);
  for (const Child& c : cs) EXPECT_TRUE(c.exited) << c.name;
}

TEST_F(Supervise, AFailingChildStopsTheOthersAndTheRunFails) {
  std::vector<Child> cs{sh("observer", "observer-0", "sleep 30"), sh("plant", "plant-0", "exit 1")};
  const SuperviseResult r = run(cs);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(cs[0].exited);  // stopped, not left running
  EXPECT_LT(r.elapsed_s, 10.0);
}

TEST_F(Supervise, AnIncompleteStartUpIsStartedAgainUpToTheRetries) {
  const std::string marker = (dir_ / "tried").string();
  // Exit 3 (start-up incomplete) the first time, 0 the second.
  const std::string script =
      "if [ -e " + marker + " ]; then exit 0; else touch " + marker + "; exit 3; fi";
  std::vector<Child> cs{sh("plant", "plant-0", script)};
  SupervisePolicy p;
  p.startup_retries = 1;
  EXPECT_EQ(run(cs, p).exit_code, -1);
  EXPECT_EQ(cs[0].startup_restarts, 1);

  fs::remove(marker);
  std::vector<Child> again{sh("plant", "plant-0", script)};
  EXPECT_EQ(run(again).exit_code, 1);  // no retries: exit 3 fails the run
}

TEST_F(Supervise, ADyingServiceIsRespawnedButAPlantIsNot) {
  const std::string marker = (dir_ / "died").string();
  const std::string script =
      "if [ -e " + marker + " ]; then exit 0; else touch " + marker + "; exit 1; fi";
  std::vector<Child> cs{sh("observer", "observer-0", script), sh("plant", "plant-0", "sleep 1")};
  SupervisePolicy p;
  p.respawn = 2;
  EXPECT_EQ(run(cs, p).exit_code, -1);
  EXPECT_EQ(cs[0].restarts, 1);
  std::vector<Child> plant{sh("plant", "plant-0", "exit 1")};
  EXPECT_EQ(run(plant, p).exit_code, 1);
}

TEST_F(Supervise, TheFlightGoesOnWithoutItsMonitorButSaysSo) {
  std::vector<Child> cs{sh("recorder", "recorder", "exit 1"), sh("plant", "plant-0", "sleep 0.5")};
  const SuperviseResult r = run(cs);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_TRUE(r.monitor_failed);
  // A monitor refusing its configuration (exit 2, e.g. its port in use) fails the run.
  std::vector<Child> bad{sh("recorder", "recorder", "exit 2"), sh("plant", "plant-0", "sleep 5")};
  EXPECT_EQ(run(bad).exit_code, 1);
}

TEST_F(Supervise, APrimaryAttitudeControllerDyingLeavesItsStandbyFlying) {
  std::vector<Child> cs{sh("attitude", "attitude-0", "kill -9 $$"),
                        sh("attitude", "attitude-standby-0", "sleep 0.5"),
                        sh("plant", "plant-0", "sleep 0.5")};
  SupervisePolicy p;
  p.standby = true;
  const SuperviseResult r = run(cs, p);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.failed_over, "attitude-0");
}

TEST_F(Supervise, ARunOverItsTimeoutIsStoppedAsFailed) {
  std::vector<Child> cs{sh("plant", "plant-0", "sleep 30")};
  SupervisePolicy p;
  p.timeout_s = 0.3;
  const SuperviseResult r = run(cs, p);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_LT(r.elapsed_s, 5.0);
  EXPECT_TRUE(cs[0].exited);
}

TEST_F(Supervise, AChildStartsAtItsDelay) {
  std::vector<Child> cs{sh("plant", "plant-0", "exit 0")};
  cs[0].start_delay_s = 0.3;
  const SuperviseResult r = run(cs);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_GE(r.elapsed_s, 0.3);
}

TEST_F(Supervise, TheStatusSaysHowEachChildEnded) {
  std::vector<Child> cs{sh("attitude", "attitude-0", "kill -9 $$"),
                        sh("attitude", "attitude-standby-0", "sleep 0.3"),
                        sh("plant", "plant-0", "exit 0")};
  SupervisePolicy p;
  p.standby = true;
  const SuperviseResult r = run(cs, p);
  const nlohmann::json st = launch_status(cs, r, 1);
  EXPECT_EQ(st["exit_code"], 1);
  EXPECT_EQ(st["failed_over"], "attitude-0");
  ASSERT_EQ(st["children"].size(), 3u);
  EXPECT_EQ(st["children"][0]["signal"], 9);  // killed: a signal, no exit code
  EXPECT_TRUE(st["children"][0]["exit_code"].is_null());
  EXPECT_EQ(st["children"][2]["exit_code"], 0);
  EXPECT_TRUE(st["children"][2]["signal"].is_null());
  EXPECT_EQ(st["children"][2]["role"], "plant");
}
