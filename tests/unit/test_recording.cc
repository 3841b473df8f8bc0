// Recording: the CSV has the columns, keeps every N-th step, and its numbers read back
// bit for bit; the summary statistics are right for a known signal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "quad/monitor/recording.h"

namespace quad {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d =
      fs::temp_directory_path() /
      ("quad_test_recording_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

TEST(Recording, CsvHasTheRequiredColumns) {
  const auto& cols = csv_columns();
  for (const char* c :
       {"t", "p_x", "p_y", "p_z", "pd_x", "pd_y", "pd_z", "err_p", "err_p_obs", "err_v_obs",
        "dq_eta", "dq_eps", "theta_hat_1", "theta_hat_2", "theta_hat_3", "thrust", "tau_norm"})
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
}

TEST(Recording, DecimationKeepsEveryNthStepAndValuesRoundTrip) {
  const fs::path dir = temp_dir();
  CsvWriter w(dir / "v.csv", 3);
  VehicleSample s;
  for (long k = 0; k < 10; ++k) {
    s.step = k;
    s.t = k * 0.1;  // 0.30000000000000004 etc. must survive
    s.truth.p_W = Vec3(1.0 / 3.0, -2e-300, 1e10 + k);
    s.reference.p_W = Vec3(0, 0, 1);
    s.actuator.tau_B = Vec3(3, 4, 0);  // |tau| = 5
    w.write(s);
  }
  w.close();
  std::ifstream in(dir / "v.csv");
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  const auto col = [&](const char* name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  std::vector<long> steps;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), header.size());
    const long k = std::stol(cells[col("step")]);
    steps.push_back(k);
    EXPECT_EQ(std::stod(cells[col("t")]), k * 0.1);
    EXPECT_EQ(std::stod(cells[col("p_x")]), 1.0 / 3.0);
    EXPECT_EQ(std::stod(cells[col("p_y")]), -2e-300);
    EXPECT_EQ(std::stod(cells[col("tau_norm")]), 5.0);
  }
  EXPECT_EQ(steps, (std::vector<long>{0, 3, 6, 9}));
  fs::remove_all(dir);
}

TEST(Recording, UnwritablePathIsNamedInTheError) {
  try {
    CsvWriter w("/nonexistent/dir/v.csv", 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write /nonexistent/dir/v.csv");
  }
}

TEST(Metrics, SignalStatisticsOfAKnownSignal) {
  // Values 4, 3, 0, 0 at t = 0..3 with tolerance 1: rms = sqrt((16+9)/4) = 2.5, max 4, final 0,
  // settled from t = 2.
  SignalAccumulator a(1.0);
  const double v[] = {4, 3, 0, 0};
  for (int i = 0; i < 4; ++i) a.add(i, v[i]);
  const SignalStats s = a.stats();
  EXPECT_DOUBLE_EQ(s.rms, 2.5);
  EXPECT_EQ(s.max, 4.0);
  EXPECT_EQ(s.final, 0.0);
  EXPECT_EQ(s.settling_time, 2.0);
  // A late excursion unsettles it; ending above the tolerance leaves it NaN.
  a.add(4, 2.0);
  EXPECT_TRUE(std::isnan(a.stats().settling_time));
  a.add(5, 0.5);
  EXPECT_EQ(a.stats().settling_time, 5.0);
}

TEST(Recording, SummaryJsonIsWritten) {
  const fs::path dir = temp_dir();
  RunAccumulator acc;
  VehicleSample s;
  s.reference.p_W = Vec3(0, 0, 0.5);
  acc.add(s);
  write_summary(dir / "summary.json", {"t", "reference", 0.001, 1, 0.5}, {{7, acc.summary()}});
  std::ifstream in(dir / "summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("\"id\": 7"), std::string::npos);
  EXPECT_NE(text.find("\"settling_time\": null"), std::string::npos);  // 0.5 m > 0.05 m
  EXPECT_NE(text.find("\"mode\": \"reference\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quad
