// TeardownWatch and the crash report: a teardown that hangs or crashes ends the process with
// the declared code; a crash before it stays a crash; a teardown that
// returns in time leaves the process alone. Each case runs in a child process (gtest's death
// tests fork), since the watch ends the process it is in.
#include <gtest/gtest.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "quad/process/teardown.h"

using namespace quad::dds;
using namespace std::chrono_literals;

namespace {
// The watch logs through spdlog; the death tests read the child's stderr.
const bool kLogToStderr = [] {
  spdlog::set_default_logger(spdlog::stderr_color_mt("teardown_test"));
  return true;
}();

// Stands for a participant deletion that never returns (it sleeps far past the limit).
void hang_under_watch(std::chrono::milliseconds limit) {
  const TeardownWatch watch("the test's teardown", limit);
  std::this_thread::sleep_for(60s);
}
}  // namespace

TEST(TeardownWatch, AHungTeardownExitsWithTheDeclaredCode) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        declare_exit(3);
        hang_under_watch(100ms);
      },
      testing::ExitedWithCode(3), "the test's teardown did not return in 0.1 s");
  EXPECT_EXIT(
      {
        declare_exit(0);  // a run that succeeded stays a success
        hang_under_watch(100ms);
      },
      testing::ExitedWithCode(0), "exiting with the run's code 0");
}

TEST(TeardownWatch, AHungTeardownWithoutADeclaredCodeIsAFailure) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(hang_under_watch(100ms), testing::ExitedWithCode(quad::code(quad::Exit::Failed)),
              "\\(none declared\\)");
  EXPECT_NE(quad::code(quad::Exit::Failed), 0);
}

TEST(TeardownWatch, ATeardownThatReturnsInTimeLeavesTheProcessAlone) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // The child's own exit (7) is what the parent sees: the watch, gone before its limit, did
  // not end the process with the declared 3.
  EXPECT_EXIT(
      {
        declare_exit(3);
        {
          const TeardownWatch watch("the test's teardown", 5000ms);
          std::this_thread::sleep_for(50ms);
        }
        std::this_thread::sleep_for(200ms);
        std::exit(7);
      },
      testing::ExitedWithCode(7), "");
}

TEST(TeardownWatch, DeclaredExitIsTheLastDeclared) {
  EXPECT_EQ(declare_exit(4), 4);
  EXPECT_EQ(declared_exit(), 4);
  EXPECT_EQ(declare_exit(0), 0);
  EXPECT_EQ(declared_exit(), 0);
}

TEST(CrashReport, ACrashAfterTheWorkIsDeclaredDoneEndsWithTheDeclaredCode) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // The work was reported (exit 4 declared), then the teardown crashed: exit 4, the signal and
  // a backtrace in the log.
  EXPECT_EXIT(
      {
        install_crash_report("test");
        declare_exit(4);
        std::raise(SIGSEGV);
      },
      testing::ExitedWithCode(4), "fatal signal SEGV");
}

TEST(CrashReport, ACrashBeforeAnyDeclaredExitStaysACrash) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        install_crash_report("test");
        std::raise(SIGSEGV);
      },
      testing::KilledBySignal(SIGSEGV), "fatal signal SEGV");
  EXPECT_EXIT(
      {
        install_crash_report("test");
        std::abort();  // e.g. a failed assertion inside Fast DDS during the run
      },
      testing::KilledBySignal(SIGABRT), "fatal signal ABRT");
}
