// The replay's model (monitor/replay/replay_model.h) streams its run.mcap: at any cursor the
// monitor it shows is the one fed with every step up to the cursor in (t, vehicle) order, as a
// monitor fed from the whole run sorted in memory would be, also when a vehicle's steps come
// late in the file; the steps held at once stay bounded by that lateness, not by the run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "quad/monitor/mcap_reader.h"
#include "quad/monitor/mcap_recording.h"
#include "replay_model.h"

namespace quad {
namespace {

namespace fs = std::filesystem;

constexpr double kDt = 0.01;  // [s]
constexpr long kSteps = 400;  // per vehicle
constexpr long kLate = 5;     // vehicle 2's steps are written this many steps late
constexpr unsigned kVehicles = 3;

// Vehicle `id`'s step k: a position error that differs per vehicle and grows with k, so that
// a step fed out of order or missed changes the monitor's current, RMS and max.
VehicleSample sample(unsigned id, long k) {
  VehicleSample s;
  s.step = k;
  s.t = kDt * static_cast<double>(k);
  s.truth.p_W = Vec3(1, 2, 3);
  s.truth.v_W = Vec3(0.5, 0, 0);
  s.truth.w_B = Vec3::Zero();
  const double off = 0.1 * id + 1e-3 * static_cast<double>(k % 97);
  s.reference = {Vec3(1 + off, 2, 3), Vec3(0.5, 0, 0), Vec3::Zero(), Vec3::Zero()};
  s.estimate.p_hat_W = s.truth.p_W + Vec3(0, off, 0);
  s.estimate.v_hat_W = s.truth.v_W;
  s.estimate.p_hat_dot_W = s.estimate.v_hat_dot_free_W = Vec3::Zero();
  s.setpoint.Q_d = s.truth.Q_WB;
  s.setpoint.thrust = 9.81;
  s.actuator.theta_hat = Vec3(0.01, 0.05, 0.05);
  return s;
}

struct Written {
  unsigned id;
  VehicleSample s;
};

// The run as the recorder could write it: vehicles 0 and 1 at step k, vehicle 2 at k - kLate,
// its last kLate steps at the end; small chunks, so that reading is many records.
std::vector<Written> write_run(const fs::path& path) {
  std::vector<Written> order;
  for (long k = 0; k < kSteps + kLate; ++k) {
    if (k < kSteps) order.push_back({0, sample(0, k)});
    if (k < kSteps) order.push_back({1, sample(1, k)});
    if (k >= kLate) order.push_back({2, sample(2, k - kLate)});
  }
  dds::McapRecording rec(path, mcap::WriterOptions{mcap::Compression::Zstd, 4096, "", "test"},
                         {{"scenario", "test"}, {"mode", "lockstep"}});
  for (const Written& w : order) rec.write_step(w.id, w.s);
  rec.close();
  return order;
}

// The independent reference: the steps sorted by (t, vehicle), those up to `t` fed to a
// monitor of its own.
FleetMonitor reference(std::vector<Written> steps, double t) {
  std::stable_sort(steps.begin(), steps.end(), [](const Written& a, const Written& b) {
    return a.s.t < b.s.t || (a.s.t == b.s.t && a.id < b.id);
  });
  FleetMonitor m;
  for (unsigned id = 0; id < kVehicles; ++id) m.expect_vehicle(static_cast<int>(id));
  for (const Written& w : steps)
    if (w.s.t <= t) m.add(static_cast<int>(w.id), w.s);
  return m;
}

void expect_same(const ReplayModel& got, const FleetMonitor& want, double at) {
  SCOPED_TRACE("cursor at t = " + std::to_string(at));
  const Snapshot a = got.snapshot(), b = want.snapshot(0, false);
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleStatus &x = a.vehicles[i], &y = b.vehicles[i];
    EXPECT_EQ(x.step, y.step) << "vehicle " << x.id;
    EXPECT_EQ(x.t, y.t) << "vehicle " << x.id;
    EXPECT_EQ(x.err_p.current, y.err_p.current) << "vehicle " << x.id;
    EXPECT_EQ(x.err_p.rms, y.err_p.rms) << "vehicle " << x.id;
    EXPECT_EQ(x.err_p.max, y.err_p.max) << "vehicle " << x.id;
    EXPECT_EQ(x.err_p_obs.rms, y.err_p_obs.rms) << "vehicle " << x.id;
    const auto sa = got.series(x.id, -1.0), sb = want.series(y.id, -1.0);
    ASSERT_EQ(sa.size(), sb.size()) << "vehicle " << x.id;
    for (std::size_t k = 0; k < sa.size(); ++k) {
      EXPECT_EQ(sa[k].t, sb[k].t);
      EXPECT_EQ(sa[k].err_p, sb[k].err_p);
    }
  }
  EXPECT_EQ(a.fleet.err_p.rms, b.fleet.err_p.rms);
  const auto fa = got.fleet_series(50), fb = want.fleet_series(50);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) EXPECT_EQ(fa[k].t, fb[k].t);
}

class ReplayModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() / ("replay_model_" + std::to_string(::getpid()) + ".mcap");
    written_ = write_run(path_);
  }
  void TearDown() override { fs::remove(path_); }
  fs::path path_;
  std::vector<Written> written_;
};

TEST_F(ReplayModelTest, AtEveryCursorForwardAndBackTheMonitorIsTheOneFedInTimeOrder) {
  ReplayModel model(path_);
  const double t_end = kDt * (kSteps - 1);  // 3.99 s
  EXPECT_DOUBLE_EQ(model.t_end(), t_end);
  expect_same(model, reference(written_, t_end), t_end);
  // Vehicle 2's step at 0.37 s is in the file after vehicles 0 and 1's steps at 0.42 s.
  for (double at : {0.37, 1.0, 1.0, 2.505, 0.2, 0.0, 3.0}) {
    EXPECT_DOUBLE_EQ(model.seek(at), at);
    expect_same(model, reference(written_, at), at);
  }
}

TEST_F(ReplayModelTest, HoldsTheStepsOfItsLatenessNotTheRun) {
  ReplayModel model(path_);
  model.seek(1.0);
  model.seek(3.99);
  const nlohmann::json info = model.info();
  EXPECT_EQ(info["steps"].get<std::size_t>(), kVehicles * kSteps);  // 1200
  // Vehicle 2's step k comes after vehicle 0's step k + 5: 5 x 0.01 s late.
  EXPECT_NEAR(info["lateness_s"].get<double>(), kLate * kDt, 1e-12);
  // Held at once: the steps of the lateness (3 vehicles x 6 steps) and those of the chunk last
  // read (4 KiB: a few steps), far below the run's 1200.
  const auto held = info["held_steps_max"].get<std::size_t>();
  EXPECT_GE(held, static_cast<std::size_t>(kLate));
  EXPECT_LE(held, 3u * (kLate + 1) + 24u) << "the heap holds more than the lateness needs";
}

TEST_F(ReplayModelTest, AStepAtANonFiniteTimeIsRefusedAsDamage) {
  const fs::path bad = path_.string() + ".nan.mcap";
  {
    dds::McapRecording rec(bad, mcap::WriterOptions{}, {{"mode", "lockstep"}});
    rec.write_step(0, sample(0, 0));
    VehicleSample s = sample(0, 1);
    s.t = std::numeric_limits<double>::quiet_NaN();
    rec.write_step(0, s);
    rec.close();
  }
  try {
    ReplayModel model(bad);
    ADD_FAILURE() << "a step at t = NaN was replayed";
  } catch (const mcap::ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("step 1 has a non-finite time"), std::string::npos)
        << e.what();
  }
  fs::remove(bad);
}

}  // namespace
}  // namespace quad
