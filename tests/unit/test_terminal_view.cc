// The terminal view: every line fits 80 columns, each vehicle has a row with its state, and
// colour marks a diverged vehicle or a stale link (only when colour is asked for).
#include <gtest/gtest.h>

#include <limits>
#include <sstream>

#include "quad/monitor/terminal_view.h"

namespace quad {
namespace {

VehicleSample sample(long k, double offset_m) {
  VehicleSample s;
  s.step = k;
  s.t = 1e-3 * static_cast<double>(k);
  s.truth.p_W = Vec3(1, 2, 3);
  s.truth.v_W = s.truth.w_B = Vec3::Zero();
  s.reference = {Vec3(1 + offset_m, 2, 3), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  s.estimate.p_hat_W = s.truth.p_W;
  s.estimate.v_hat_W = s.estimate.p_hat_dot_W = s.estimate.v_hat_dot_free_W = Vec3::Zero();
  s.setpoint.Q_d = s.truth.Q_WB;
  s.setpoint.thrust = 9.81;
  return s;
}

Snapshot fleet_of_three() {
  FleetMonitor m;
  for (long k = 0; k <= 1500; ++k) {
    m.add(0, sample(k, 0.0));
    m.add(1, sample(k, 123.0));  // beyond the 50 m divergence bound
  }
  m.add(2, sample(0, 0.2));
  LinkStats l;
  l.samples = 1;
  l.age_s = 0.0;
  m.report_link("actuator", "plant", 2, l, 0);  // then silence: stale at t = 1 s
  return m.snapshot(1000000000LL);
}

TerminalViewOptions plain() {
  TerminalViewOptions o;
  o.colour = false;
  return o;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST(TerminalView, EveryLineFitsEightyColumnsWithoutColour) {
  const std::string t = render_table(fleet_of_three(), plain());
  for (const auto& l : lines(t)) EXPECT_LE(l.size(), 80u) << l;
  EXPECT_EQ(t.find('\033'), std::string::npos);  // no escape codes when colour is off
}

TEST(TerminalView, OneRowPerVehicleWithItsStateAndAFleetLine) {
  const auto ls = lines(render_table(fleet_of_three(), plain()));
  ASSERT_EQ(ls.size(), 1u + 3u + 2u);  // header, 3 vehicles, fleet, links
  EXPECT_NE(ls[1].find("settled"), std::string::npos) << ls[1];
  EXPECT_NE(ls[2].find("DIVERGED"), std::string::npos) << ls[2];
  EXPECT_NE(ls[3].find("STALE"), std::string::npos) << ls[3];
  EXPECT_NE(ls[4].find("fleet: 1/3 settled, 1 diverged"), std::string::npos) << ls[4];
  EXPECT_NE(ls[5].find("1 stale"), std::string::npos) << ls[5];
}

TEST(TerminalView, ColourMarksTheDivergedVehicleInRed) {
  const auto ls = lines(render_table(fleet_of_three(), TerminalViewOptions{}));
  EXPECT_NE(ls[2].find("\033[31mDIVERGED"), std::string::npos) << ls[2];
  EXPECT_NE(ls[1].find("\033[32msettled"), std::string::npos) << ls[1];
}

TEST(TerminalView, LogLineNamesTheFleetCounts) {
  const std::string l = render_log_line(fleet_of_three());
  EXPECT_NE(l.find("settled 1/3 diverged 1"), std::string::npos) << l;
  EXPECT_NE(l.find("stale 1"), std::string::npos) << l;
}

}  // namespace
}  // namespace quad
