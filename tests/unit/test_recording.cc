// Recording: the CSV has its documented columns, keeps every N-th step, and its numbers read back
// bit for bit; the summary statistics are right for a known signal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "quad/monitor/links_csv.h"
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

TEST(Recording, ThePlantsRotorSpeedsAppliedWrenchAndWindAreColumns) {
  const fs::path dir = temp_dir();
  CsvWriter w(dir / "v.csv", 1);
  VehicleSample s;
  s.plant.rotor_speeds = Vec4(101.5, 202.25, 303.125, 1.0 / 7.0);
  s.plant.applied = {9.81, Vec3(0.1, -0.2, 0.3)};
  s.plant.wind_W = Vec3(2.0, -1e-17, 0.5);
  w.write(s);
  w.close();
  std::ifstream in(dir / "v.csv");
  std::string head, line;
  std::getline(in, head);
  std::getline(in, line);
  const auto header = split(head), cells = split(line);
  ASSERT_EQ(cells.size(), header.size());
  const auto at = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return std::stod(cells[static_cast<std::size_t>(it - header.begin())]);
  };
  EXPECT_EQ(at("omega_1"), 101.5);
  EXPECT_EQ(at("omega_2"), 202.25);
  EXPECT_EQ(at("omega_3"), 303.125);
  EXPECT_EQ(at("omega_4"), 1.0 / 7.0);  // round trip, bit for bit
  EXPECT_EQ(at("applied_thrust"), 9.81);
  EXPECT_EQ(at("applied_tau_x"), 0.1);
  EXPECT_EQ(at("applied_tau_y"), -0.2);
  EXPECT_EQ(at("applied_tau_z"), 0.3);
  EXPECT_EQ(at("wind_x"), 2.0);
  EXPECT_EQ(at("wind_y"), -1e-17);
  EXPECT_EQ(at("wind_z"), 0.5);
  fs::remove_all(dir);
}

TEST(Recording, UnwritablePathIsNamedInTheError) {
  try {
    CsvWriter w("/nonexistent/dir/v.csv", 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot write /nonexistent/dir/v.csv: No such file or directory");
  }
}

// Every line of `path` has the header's number of cells and the file ends with a newline;
// returns the number of data lines.
long whole_lines(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << path;
  std::stringstream lines(text);
  std::string line;
  std::getline(lines, line);
  const std::size_t cells = split(line).size();
  EXPECT_EQ(cells, csv_columns().size());
  long n = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(split(line).size(), cells) << "line " << n + 2 << ": " << line;
    ++n;
  }
  return n;
}

VehicleSample sample(long k) {
  VehicleSample s;
  s.step = k;
  s.t = 0.001 * static_cast<double>(k);
  s.truth.p_W = Vec3(1.0 / 3.0, 2.0 / 3.0, 1e-7 * static_cast<double>(k));
  return s;
}

TEST(Recording, APlantedSymlinkIsRefusedNotWrittenThrough) {
  const fs::path dir = temp_dir();
  { std::ofstream(dir / "precious.txt") << "keep me\n"; }
  fs::create_symlink(dir / "precious.txt", dir / "vehicle_0.csv");
  try {
    CsvWriter w(dir / "vehicle_0.csv", 1);
    ADD_FAILURE() << "the symlink was followed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle_0.csv: it is a symbolic link"), std::string::npos)
        << e.what();
  }
  std::ifstream in(dir / "precious.txt");
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "keep me");
  fs::remove_all(dir);
}

// A full disk, as RLIMIT_FSIZE makes it (a write past the limit fails with EFBIG after a
// partial write): reported by the write that meets it, and the file cut back to whole lines.
TEST(Recording, AFullDiskIsReportedAtOnceAndLeavesWholeLines) {
  const fs::path dir = temp_dir();
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  const rlim_t limit = 3 * CsvWriter::kFlushBytes + 1000;  // not on a line boundary
  rlimit small = old;
  small.rlim_cur = limit;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  long written = 0;
  std::string error;
  {
    CsvWriter w(dir / "v.csv", 1);
    try {
      for (long k = 0; k < 100000; ++k, ++written) w.write(sample(k));
      w.close();
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old), 0);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_NE(error.find("error writing " + (dir / "v.csv").string() + ": File too large"),
            std::string::npos)
      << error;
  // Found within one buffer of the limit: some 300-byte lines past 3 x 64 KiB, not the end.
  EXPECT_LT(written, 100000);
  const long lines = whole_lines(dir / "v.csv");
  EXPECT_GT(lines, 0);
  EXPECT_LE(fs::file_size(dir / "v.csv"), limit);
  EXPECT_GT(fs::file_size(dir / "v.csv"), limit - CsvWriter::kFlushBytes - 1000);
  fs::remove_all(dir);
}

// A writer killed (SIGKILL) while it writes leaves whole lines, but for a part line when the
// kill lands inside a write(2) (Linux may cut one at a page); trim_torn_line() removes it.
TEST(Recording, AKilledWriterLeavesWholeLinesOnceTrimmed) {
  const fs::path dir = temp_dir();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    CsvWriter w(dir / "v.csv", 1);
    for (long k = 0;; ++k) w.write(sample(k));
  }
  // Until a few buffers are out, then kill it in the middle of its writing.
  for (int i = 0; i < 500 && (!fs::exists(dir / "v.csv") ||
                              fs::file_size(dir / "v.csv") < 4 * CsvWriter::kFlushBytes);
       ++i)
    ::usleep(2000);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto size = static_cast<long>(fs::file_size(dir / "v.csv"));
  const long cut = trim_torn_line(dir / "v.csv");
  EXPECT_GE(cut, 0);
  EXPECT_LT(cut, 1000);  // less than a line (about 400 bytes)
  EXPECT_EQ(static_cast<long>(fs::file_size(dir / "v.csv")), size - cut);
  EXPECT_GE(whole_lines(dir / "v.csv"), 4 * static_cast<long>(CsvWriter::kFlushBytes) / 1000);
  EXPECT_EQ(trim_torn_line(dir / "v.csv"), 0);  // nothing more to cut
  fs::remove_all(dir);
}

TEST(Recording, TrimTornLineCutsBackToTheLastNewline) {
  const fs::path dir = temp_dir();
  { std::ofstream(dir / "a.csv") << "x,y\n1,2\n3,"; }
  EXPECT_EQ(trim_torn_line(dir / "a.csv"), 2);
  EXPECT_EQ(fs::file_size(dir / "a.csv"), 8u);
  { std::ofstream(dir / "b.csv") << "no newline at all"; }
  EXPECT_EQ(trim_torn_line(dir / "b.csv"), 17);
  EXPECT_EQ(fs::file_size(dir / "b.csv"), 0u);
  fs::remove_all(dir);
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
  write_summary(dir / "summary.json", {"t", "reference", 0.001, 1, 0.5},
                {{7, acc.summary(), 0, 1, 0, true}});
  std::ifstream in(dir / "summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("\"id\": 7"), std::string::npos);
  EXPECT_NE(text.find("\"settling_time\": null"), std::string::npos);  // 0.5 m > 0.05 m
  EXPECT_NE(text.find("\"mode\": \"reference\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));  // renamed into place
  fs::remove_all(dir);
}

// What summary.json says of a run: steps flown between the first and last recorded, the
// real-time factor from them, and whether it is complete and converged.
TEST(Recording, SummarySaysWhatWasFlownAndWhetherItIsCompleteAndConverged) {
  RunAccumulator settled, off;
  VehicleSample s;  // p = p_d: |dp| = 0
  settled.add(s);
  s.reference.p_W = Vec3(0, 0, 0.6);  // 0.6 m off: not within the default 0.5 m
  off.add(s);
  // Stopped at step 3500 of 10000 after 3.5 s of wall time, from step 0.
  const RunInfo info{"t", "realtime", 0.001, 10000, 3.5};
  nlohmann::json j = summary_json(info, {{0, settled.summary(), 0, 3500, 0, false}});
  EXPECT_EQ(j["steps"], 10000);
  EXPECT_EQ(j["steps_flown"], 3500);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 3500 * 0.001 / 3.5);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["vehicles"][0]["last_step"], 3500);
  // Recorded to the end, but with 12 steps given up: not complete.
  j = summary_json(info, {{0, settled.summary(), 0, 10000, 12, true}});
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["vehicles"][0]["steps_dropped"], 12);
  // Whole, and one vehicle of two not settled.
  j = summary_json(
      info, {{0, settled.summary(), 0, 10000, 0, true}, {1, off.summary(), 0, 10000, 0, true}});
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["converged"], false);
  EXPECT_EQ(j["vehicles"][1]["converged"], false);
}

TEST(Recording, LinksCsvRowsReadBackFieldByField) {
  const fs::path dir = temp_dir();
  LinkRow r;
  r.t = 2.5;
  r.wall_ns = 1765000000123456789LL;
  r.topic = "estimate";
  r.reader = "position,0";  // a comma would split the row: written as '_'
  r.vehicle = 3;
  r.samples = 1250;
  r.rate_hz = 499.5;
  r.latency_p50_us = 20123.25;
  r.latency_p99_us = 1.0 / 3.0;
  r.lost = 7;
  r.refused = 2;
  r.gap_max_s = 0.0215;
  {
    LinksCsvWriter w(dir / "links.csv");
    w.write(r);
    w.close();
  }
  std::ifstream in(dir / "links.csv");
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(split(header), link_columns());
  const auto f = split(line);
  ASSERT_EQ(f.size(), link_columns().size());
  EXPECT_EQ(f[0], "2.5");
  EXPECT_EQ(f[1], "1765000000123456789");
  EXPECT_EQ(f[2], "estimate");
  EXPECT_EQ(f[3], "position_0");
  EXPECT_EQ(f[4], "3");
  EXPECT_EQ(std::stod(f[7]), 20123.25);
  EXPECT_EQ(std::stod(f[8]), 1.0 / 3.0);  // shortest round trip: the same double
  EXPECT_EQ(f[9], "7");
  EXPECT_EQ(f[14], "2");
  EXPECT_EQ(f[15], "0.0215");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quad
