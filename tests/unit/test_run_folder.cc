// The output folder a run owns (quad/monitor/run_folder.h) and the verdict the launcher
// draws from what the run left there (verdict.h), on real files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "quad/monitor/run_folder.h"
#include "quad/runtime/service.h"
#include "verdict.h"

namespace quad::launch {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("quad_test_run_folder_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(d);
  return d;
}

std::string error_of(const fs::path& dir, const std::string& id, bool force) {
  try {
    RunFolder f(dir, id, force);
  } catch (const dds::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, ANewFolderIsCreatedAndLockedWithTheRunId) {
  const fs::path d = fresh_dir();
  {
    RunFolder f(d, "run1", false);
    EXPECT_FALSE(f.joined());
    std::ifstream in(d / ".quad.lock");
    std::string id;
    in >> id;
    EXPECT_EQ(id, "run1");
  }
  // Over: its lock file alone does not make the folder non-empty.
  EXPECT_EQ(error_of(d, "run2", false), "");
  fs::remove_all(d);
}

TEST(RunFolder, ANonEmptyFolderIsRefusedUnlessForcedWhichClearsIt) {
  const fs::path d = fresh_dir();
  fs::create_directories(d / "logs");
  std::ofstream(d / "vehicle_7.csv") << "old\n";
  std::ofstream(d / ".quad.lock") << "old\n";  // an earlier run's folder
  EXPECT_NE(error_of(d, "run1", false).find("is not empty (2 entries"), std::string::npos)
      << error_of(d, "run1", false);
  EXPECT_TRUE(fs::exists(d / "vehicle_7.csv"));
  {
    RunFolder f(d, "run1", true);
    EXPECT_EQ(f.cleared(), 2);
  }
  EXPECT_FALSE(fs::exists(d / "vehicle_7.csv"));
  EXPECT_FALSE(fs::exists(d / "logs"));
  fs::remove_all(d);
}

// --force replaces a run's folder, never a folder of someone's files (no .quad.lock): it is
// refused as it was, the lock it would have taken not left behind.
TEST(RunFolder, ForceRefusesAFolderThatHoldsNoRun) {
  const fs::path d = fresh_dir();
  fs::create_directories(d / "thesis");
  std::ofstream(d / "notes.txt") << "mine\n";
  const std::string why = error_of(d, "run1", true);
  EXPECT_NE(why.find("holds 2 entries"), std::string::npos) << why;
  EXPECT_NE(why.find("but no earlier run (no .quad.lock): --force replaces only a run's folder"),
            std::string::npos)
      << why;
  EXPECT_TRUE(fs::exists(d / "notes.txt"));
  EXPECT_TRUE(fs::exists(d / "thesis"));
  EXPECT_FALSE(fs::exists(d / ".quad.lock"));
  fs::remove_all(d);
}

TEST(RunFolder, ForceRemovesASymlinkWithoutFollowingIt) {
  const fs::path d = fresh_dir(), target = d.string() + "_target";
  fs::create_directories(d);
  std::ofstream(d / ".quad.lock") << "old\n";
  fs::create_directories(target);
  std::ofstream(target / "precious.txt") << "keep\n";
  fs::create_directory_symlink(target, d / "logs");
  { RunFolder f(d, "run1", true); }
  EXPECT_FALSE(fs::exists(d / "logs"));
  EXPECT_TRUE(fs::exists(target / "precious.txt"));
  fs::remove_all(d);
  fs::remove_all(target);
}

TEST(RunFolder, ALockFileThatIsASymlinkIsRefused) {
  const fs::path d = fresh_dir();
  fs::create_directories(d);
  fs::create_symlink("/etc/hostname", d / ".quad.lock");
  EXPECT_NE(error_of(d, "run1", false).find("a symbolic link (refused)"), std::string::npos);
  fs::remove_all(d);
}

// A second run while a launcher of the first holds the folder (another process: flock is per
// open file) is refused naming the run in it; a launcher of the same run joins it.
TEST(RunFolder, AnotherRunIsRefusedWhileTheFirstRunsAndTheSameRunJoins) {
  const fs::path d = fresh_dir();
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RunFolder f(d, "first", false);
    char c = 1;
    (void)!::write(ready[1], &c, 1);
    (void)!::read(done[0], &c, 1);
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(error_of(d, "second", true),
            "output folder " + d.string() +
                " is in use by run 'first' (a launcher of it still runs): wait for it to end, or "
                "give another --out");
  {
    RunFolder same(d, "first", false);
    EXPECT_TRUE(same.joined());
  }
  (void)!::write(done[1], &c, 1);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(error_of(d, "second", true), "");  // the first is over
  fs::remove_all(d);
}

TEST(RunId, FreshOnesDifferAndDerivedOnesAgree) {
  EXPECT_NE(fresh_run_id(), fresh_run_id());
  EXPECT_EQ(fresh_run_id().size(), 12u);
  EXPECT_EQ(derived_run_id("hosts: [a]"), derived_run_id("hosts: [a]"));
  EXPECT_NE(derived_run_id("hosts: [a]"), derived_run_id("hosts: [b]"));
  EXPECT_EQ(dds::run_id_problem("lab-3_a"), "");
  EXPECT_NE(dds::run_id_problem(""), "");
  EXPECT_NE(dds::run_id_problem("a/b"), "");
  EXPECT_NE(dds::run_id_problem(std::string(33, 'a')), "");
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(Verdict, AWholeConvergedRunIsZeroAndEachFailureIsNamed) {
  const fs::path d = fresh_dir();
  write(d / "plant.json", R"({"crashes": [], "stall": null})");
  const std::string good = R"({"steps": 100, "converge_within": 0.005, "vehicles": [
      {"id": 0, "complete": true, "converged": true, "first_step": 0, "last_step": 100,
       "steps_dropped": 0, "err_p": {"final": 0.01}}]})";
  write(d / "summary.json", good);
  EXPECT_EQ(judge(0, {d / "plant.json"}, d / "summary.json").exit_code, 0);
  // Not settled: 4, naming the vehicle and its final error.
  std::string text = good;
  text.replace(text.find("\"converged\": true"), 17, "\"converged\": false");
  write(d / "summary.json", text);
  Verdict v = judge(0, {d / "plant.json"}, d / "summary.json");
  EXPECT_EQ(v.exit_code, code(Exit::NotConverged));
  ASSERT_EQ(v.unsettled.size(), 1u);
  EXPECT_EQ(v.unsettled[0],
            "vehicle 0: ended 0.01 m from its reference, more than converge_within 0.005 m");
  // Gaps in the recording: 5.
  text = good;
  text.replace(text.find("\"complete\": true"), 16, "\"complete\": false");
  text.replace(text.find("\"steps_dropped\": 0"), 18, "\"steps_dropped\": 12");
  write(d / "summary.json", text);
  v = judge(0, {d / "plant.json"}, d / "summary.json");
  EXPECT_EQ(v.exit_code, code(Exit::RecordingGaps));
  ASSERT_EQ(v.gaps.size(), 1u);
  EXPECT_EQ(v.gaps[0], "vehicle 0: recorded steps 0 to 100 of 0 to 100, 12 dropped");
  // A crash and a stall in a plant's status: 1, both named.
  write(d / "summary.json", good);
  write(d / "plant.json", R"({"crashes": ["vehicle 3 at step 0: a state that is not finite"],
                              "stall": "the loop stalled: no step for 10.0 s"})");
  v = judge(0, {d / "plant.json"}, d / "summary.json");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_EQ(v.failures.size(), 2u);
  // A crashed vehicle's recording ends at its crash: the crash is its one failure, no gap.
  text = good;
  text.replace(text.find("\"complete\": true"), 16, "\"complete\": false");
  write(d / "summary.json", text);
  write(d / "plant.json", R"({"crashes": ["vehicle 0 at step 1: body rate 2.9e+03 rad/s"],
                              "vehicles": [{"id": 0, "crashed": true}]})");
  v = judge(0, {d / "plant.json"}, d / "summary.json");
  EXPECT_EQ(v.exit_code, 1);
  ASSERT_EQ(v.failures.size(), 1u);
  EXPECT_EQ(v.failures[0], "vehicle 0 at step 1: body rate 2.9e+03 rad/s (crashed)");
  EXPECT_TRUE(v.gaps.empty());
  write(d / "plant.json", R"({"crashes": ["vehicle 3 at step 0: a state that is not finite"],
                              "stall": "the loop stalled: no step for 10.0 s"})");
  // A missing summary is a failure; an interrupted run keeps its 130.
  v = judge(0, {}, d / "nope.json");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_NE(v.failures[0].find("nope.json: missing"), std::string::npos);
  EXPECT_EQ(judge(130, {d / "plant.json"}, d / "summary.json").exit_code, 130);
  // ... and a run that failed already (the recorder on a full disk) is not also "missing"
  // its summary; an unreadable one still is named.
  v = judge(1, {}, d / "nope.json");
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_TRUE(v.failures.empty());
  write(d / "torn.json", "{\"steps\": 1");
  v = judge(1, {}, d / "torn.json");
  ASSERT_EQ(v.failures.size(), 1u);
  EXPECT_NE(v.failures[0].find("torn.json: not readable JSON"), std::string::npos);
  fs::remove_all(d);
}

}  // namespace
}  // namespace quad::launch
