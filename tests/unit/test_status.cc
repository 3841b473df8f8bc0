// The status file (quad/runtime/status.h): written whole, read back as it was; the latency
// percentiles it reports, by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "quad/runtime/status.h"

namespace fs = std::filesystem;
using quad::dds::percentiles;
using quad::dds::write_status;

TEST(Status, IsWrittenWholeAndReadsBack) {
  const fs::path dir = fs::temp_directory_path() / ("quad_status_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "plant-0.status.json";
  write_status(file, {{"role", "plant"}, {"digest", "00ff"}, {"steps", 2000}});
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));  // renamed into place
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["role"], "plant");
  EXPECT_EQ(j["digest"], "00ff");
  EXPECT_EQ(j["steps"], 2000);
  write_status("", {{"role", "none"}});  // no file asked for: nothing written, no throw
  fs::remove_all(dir);
}

TEST(Status, PercentilesAreTheSortedSamplesAtP50AndP99) {
  std::vector<double> us;
  for (int i = 100; i >= 1; --i) us.push_back(i);  // 1 .. 100, unsorted
  const nlohmann::json p = percentiles(us);
  // index floor(f (n - 1)): p50 at 49 -> 50, p99 at 98 -> 99
  EXPECT_EQ(p["p50_us"], 50.0);
  EXPECT_EQ(p["p99_us"], 99.0);
  EXPECT_EQ(p["max_us"], 100.0);
  EXPECT_EQ(p["count"], 100);
  const nlohmann::json none = percentiles(std::vector<double>{});
  EXPECT_TRUE(none["p50_us"].is_null());
  EXPECT_EQ(none["count"], 0);
}
