// The plant's loop keeping (quad/roles/loop_keeping.h): the inner loop's delay margin from
// the gains and the true inertia, the bound and window it defaults to, and when a window of
// late commands is a loop that fell behind (most of them late) and when a stall (a few).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "quad/roles/loop_keeping.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;

TEST(InnerLoopDelayMargin, IsAQuarterTurnOfTheFastestRateLoopLessHalfAControlPeriod) {
  RoleSetup s = paper_setup(Mode::Realtime, 2);
  // Paper: K_xi 3 N m s/rad over J_x 0.01 kg m^2 is 300 rad/s, the fastest of the three
  // axes (J_y = J_z = 0.05: 60 rad/s); pi / 600 s = 5.236 ms, less 1 ms at 500 Hz.
  EXPECT_NEAR(inner_loop_delay_margin_s(s.vehicles, 0.002), M_PI / 600.0 - 0.001, 1e-12);
  EXPECT_NEAR(inner_loop_delay_margin_s(s.vehicles, 0.004), M_PI / 600.0 - 0.002, 1e-12);
  // A lighter second vehicle about z, 0.004 kg m^2: 750 rad/s sets the fleet's margin.
  s.vehicles[1].plant.inertia = Vec3(0.01, 0.05, 0.004);
  EXPECT_NEAR(inner_loop_delay_margin_s(s.vehicles, 0.002), M_PI / 1500.0 - 0.001, 1e-12);
  // A period too long for the gains leaves none.
  EXPECT_EQ(inner_loop_delay_margin_s(s.vehicles, 0.01), 0.0);
}

TEST(LoopKeeping, TheBoundIsThreeQuartersOfTheMarginUnlessTheScenarioGivesOneAndTheWindow100ms) {
  RoleSetup s = paper_setup(Mode::Realtime);
  LoopKeeping::Params p = LoopKeeping::from(s);
  EXPECT_NEAR(p.bound_s, 0.75 * (M_PI / 600.0 - 0.001), 1e-12);  // 3.177 ms
  EXPECT_EQ(p.window_periods, 50);                               // 0.1 s of 2 ms periods
  s.realtime.lateness_bound_s = 0.004;
  s.control_dt = 0.02;
  p = LoopKeeping::from(s);
  EXPECT_EQ(p.bound_s, 0.004);
  EXPECT_EQ(p.window_periods, 10);  // 0.1 s is 5 periods of 20 ms: 10 at least
}

namespace {

// `late` of the window's 50 periods with every one of 8 commands 30 ms late, the rest
// 0.5 ms: whether the window says the loop fell behind, at its last period.
bool behind_after(int late) {
  LoopKeeping keeping({0.002, 50, 0.002, "test"});
  bool said = false;
  for (long k = 1; k <= 50; ++k) {
    for (int v = 0; v < 8; ++v) keeping.add(k <= late ? 0.030 : 0.0005);
    said = keeping.end_period(k, 8) || said;
  }
  return said;
}

}  // namespace

TEST(LoopKeeping, FallenBehindWhenMoreThanHalfTheWindowsCommandsCameLate) {
  // 25 late periods of 50 are 200 of 400 commands: half, not more (a long stall).
  EXPECT_FALSE(behind_after(25));
  LoopKeeping keeping({0.002, 50, 0.002, "test"});
  for (long k = 1; k <= 60; ++k) {
    keeping.add(k <= 25 ? 0.030 : 0.0005);
    keeping.end_period(k, 1);
  }
  EXPECT_EQ(keeping.worst_late_share(), 0.5);  // periods 1 to 50: 25 of 50
  EXPECT_TRUE(behind_after(26));               // 208 of 400
  EXPECT_FALSE(behind_after(0));
}

TEST(LoopKeeping, SaysItOnceAfterAWholeWindowWithTheMedian) {
  LoopKeeping keeping({0.002, 50, 0.002, "test"});
  for (long k = 1; k <= 49; ++k) {
    keeping.add(0.0032);  // every command 3.2 ms late, but not yet a window of them
    EXPECT_FALSE(keeping.end_period(k, 1));
  }
  keeping.add(0.0032);
  EXPECT_TRUE(keeping.end_period(50, 1));
  EXPECT_TRUE(keeping.behind());
  // The median's bin of 0.5 ms: 3.0 to 3.5 ms; the step and time it was found at.
  EXPECT_NE(keeping.reason().find("the median 3.0 to 3.5 ms"), std::string::npos);
  EXPECT_NE(keeping.reason().find("from step 50 (0.100 s)"), std::string::npos);
  keeping.add(0.0032);
  EXPECT_FALSE(keeping.end_period(51, 1));  // once
  EXPECT_TRUE(keeping.behind());
}

TEST(LoopKeeping, AWindowWithoutCommandsIsNotBehind) {
  // The failsafe's timeout takes vehicles whose commands stopped; no command says nothing
  // about lateness.
  LoopKeeping keeping({0.002, 10, 0.002, "test"});
  for (long k = 1; k <= 30; ++k) EXPECT_FALSE(keeping.end_period(k, 8));
}

TEST(LoopKeeping, AWindowWithFewerThanAQuarterOfItsCommandsIsSilentNotSlow) {
  // A restarted controller: of 8 vehicles' 50 periods (400 commands due), 99 came, all 12 ms
  // late: silent (the failsafe's case). 100 of them (a quarter) is a loop that is slow.
  const auto behind = [](int came) {
    LoopKeeping keeping({0.002, 50, 0.002, "test"});
    bool said = false;
    for (long k = 1; k <= 50; ++k) {
      for (int i = 0; i < 8; ++i)
        if ((k - 1) * 8 + i < came) keeping.add(0.012);
      said = keeping.end_period(k, 8) || said;
    }
    return said;
  };
  EXPECT_FALSE(behind(99));
  EXPECT_TRUE(behind(100));
}

TEST(LoopKeeping, CommandsOnTheirWayThroughAMachineStallAreNotThePace) {
  // 8 vehicles: a 60 ms stall makes the commands of 30 of a window's 50 periods 30 ms late
  // (240 of 400, 60 %: behind if counted); the 10 ms after it, on time.
  LoopKeeping keeping({0.002, 50, 0.002, "test"});
  bool said = false;
  for (long k = 1; k <= 50; ++k) {
    for (int v = 0; v < 8; ++v) keeping.add(k <= 30 ? 0.030 : 0.0005, k <= 30);
    said = keeping.end_period(k, 8) || said;
  }
  EXPECT_FALSE(said);
  EXPECT_EQ(keeping.commands_in_stalls(), 240);
  // The 160 counted were on time: nothing late in a window of them.
  EXPECT_EQ(keeping.worst_late_share(), 0.0);
}

namespace {

// 1 vehicle, 1000 periods of 2 ms (2 s): every period's command late (30 ms) and in a stall
// when `stalled(k)`, on time outside. Whether (and at which period) the loop was behind.
long behind_at(const std::function<bool(long)>& stalled, std::string* reason = nullptr) {
  LoopKeeping keeping({0.002, 50, 0.002, "test"});
  for (long k = 1; k <= 1000; ++k) {
    keeping.add(stalled(k) ? 0.030 : 0.0005, stalled(k));
    if (keeping.end_period(k, 1)) {
      if (reason) *reason = keeping.reason();
      return k;
    }
  }
  return 0;
}

}  // namespace

TEST(LoopKeeping, AMachineThatStallsMostOfASecondIsBehind) {
  // Stalled 60 of every 100 periods (0.12 s of each 0.2 s): the last second (500 periods)
  // seen whole at period 500, 300 of its 500 commands through a stall.
  std::string reason;
  EXPECT_EQ(behind_at([](long k) { return k % 100 < 60; }, &reason), 500);
  EXPECT_NE(reason.find("60 % of the 500 commands of the last 1.000 s were on their way while "
                        "the machine stalled"),
            std::string::npos)
      << reason;
  // Half of them (50 of every 100) is not most.
  EXPECT_EQ(behind_at([](long k) { return k % 100 < 50; }), 0);
  // One stall of 0.4 s in the 2 s: 200 of a second's 500.
  EXPECT_EQ(behind_at([](long k) { return k >= 300 && k < 500; }), 0);
}
