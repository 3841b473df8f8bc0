// Writing a run to disk: one CSV per vehicle (the columns below, shortest round-trip decimal
// form, so numbers survive a write and a read bit for bit) and a summary JSON for the run.
// Shared by the reference runner and the distributed recorder.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "quad/monitor/metrics.h"

namespace quad {

// Header of the per-vehicle CSV, in column order.
const std::vector<std::string>& csv_columns();

class CsvWriter {
 public:
  // Opens (truncates) `path`; keeps a sample when step % decimation == 0. Throws
  // std::runtime_error naming the path when it cannot be written.
  CsvWriter(const std::filesystem::path& path, long decimation);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void write(const VehicleSample& s);
  // Flushes and closes; throws on a write error (disk full, ...).
  void close();

 private:
  std::filesystem::path path_;
  long decimation_;
  std::FILE* file_ = nullptr;
  std::string line_;
};

struct VehicleSummary {
  int id = 0;
  RunSummary run;
};

struct RunInfo {
  std::string scenario;  // scenario name
  std::string mode;      // "reference", "lockstep", "realtime"
  double dt = 0.0;       // [s]
  long steps = 0;        // steps simulated
  double wall_time = 0;  // [s]
};

// Writes the summary JSON; throws std::runtime_error naming the path on failure.
void write_summary(const std::filesystem::path& path, const RunInfo& info,
                   const std::vector<VehicleSummary>& vehicles);

}  // namespace quad
