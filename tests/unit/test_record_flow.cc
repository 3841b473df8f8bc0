// Lock-step flow control of the recording (quad/roles/record_flow.h): the plant waits for the
// slowest live monitor, never for a silent one, and runs free without monitors.
#include <gtest/gtest.h>

#include "quad/roles/record_flow.h"

using quad::roles::RecordFlow;

TEST(RecordFlow, RunsFreeWithoutAMonitorReadingTheFeed) {
  RecordFlow f(96, 3.0);
  EXPECT_TRUE(f.may_step(0, 1000000, /*matched=*/0, 0.0));
}

TEST(RecordFlow, AVehicleStaysWithinTheWindowOfAMonitor) {
  RecordFlow f(96, 3.0);
  f.report("a", 0, -1, 0.0);                // started: nothing recorded yet
  EXPECT_TRUE(f.may_step(0, 95, 1, 0.1));   // 95 - (-1) = 96: not beyond the window
  EXPECT_FALSE(f.may_step(0, 96, 1, 0.1));  // 97 ahead
  f.report("a", 0, 31, 0.2);
  EXPECT_TRUE(f.may_step(0, 127, 1, 0.2));  // 127 - 31 = 96
  EXPECT_FALSE(f.may_step(0, 128, 1, 0.2));
}

TEST(RecordFlow, TheSlowestOfTwoMonitorsHoldsTheVehicle) {
  RecordFlow f(96, 3.0);
  f.report("fast", 0, 500, 1.0);
  f.report("slow", 0, 100, 1.0);
  EXPECT_FALSE(f.may_step(0, 200, 2, 1.0));  // 200 - 100 = 100 > 96
  EXPECT_TRUE(f.may_step(0, 196, 2, 1.0));
  // Per vehicle: vehicle 1 is known to neither, so both hold it at the window from -1.
  EXPECT_FALSE(f.may_step(1, 96, 2, 1.0));
}

TEST(RecordFlow, ReportsNeverGoBack) {
  RecordFlow f(96, 3.0);
  f.report("a", 0, 300, 0.0);
  f.report("a", 0, 100, 0.1);  // an older report arriving late
  EXPECT_TRUE(f.may_step(0, 396, 1, 0.1));
}

TEST(RecordFlow, ASilentMonitorIsDroppedAndTakenBackWhenItReports) {
  RecordFlow f(96, 3.0);
  f.report("dead", 0, 10, 0.0);
  f.report("live", 0, 1000, 3.5);
  EXPECT_TRUE(f.may_step(0, 1000, 2, 3.5));  // "dead" silent 3.5 s > 3 s: not waited for
  ASSERT_EQ(f.take_events().size(), 1u);
  f.report("dead", 0, 980, 4.0);
  EXPECT_FALSE(f.may_step(0, 1100, 2, 4.0));  // back: 1100 - 980 > 96
  EXPECT_EQ(f.take_events().size(), 1u);
}
