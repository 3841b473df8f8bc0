// Writing a run to disk: one CSV per vehicle (the columns below, shortest round-trip decimal
// form, so numbers survive a write and a read bit for bit) and a summary JSON for the run.
// Shared by the reference runner and the distributed recorder.
#pragma once

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "quad/monitor/line_file.h"
#include "quad/monitor/metrics.h"

namespace quad {

// The recorder's exit status when it stopped on one: its launcher ends the run (exit 1).

// Header of the per-vehicle CSV, in column order.
const std::vector<std::string>& csv_columns();

// A per-vehicle CSV: a LineFile (line_file.h: never torn, no symlink followed, a failed write
// reported at once with the file cut back to whole lines) of the columns above.
class CsvWriter {
 public:
  static constexpr std::size_t kFlushBytes = LineFile::kFlushBytes;
  static constexpr double kFlushSeconds = LineFile::kFlushSeconds;

  // Creates (truncates) `path`; keeps a sample when step % decimation == 0. Throws
  // RecordingWriteError naming the path when it cannot be written.
  CsvWriter(const std::filesystem::path& path, long decimation);

  void write(const VehicleSample& s);
  void flush_if_due() { file_.flush_if_due(); }
  void flush() { file_.flush(); }
  void close() { file_.close(); }
  const std::filesystem::path& path() const { return file_.path(); }

 private:
  LineFile file_;
  long decimation_;
  std::string line_;
};

// Cuts `path` back to its last newline; returns the bytes removed (0: it ended on a whole
// line). Throws std::runtime_error naming the path when it cannot.
long trim_torn_line(const std::filesystem::path& path);

struct VehicleSummary {
  int id = 0;
  RunSummary run;
  long first_step = 0;  // the first and last step recorded (-1: none)
  long last_step = -1;
  long dropped = 0;       // steps between them given up (real time: incomplete in the window)
  bool complete = false;  // recorded to the scenario's last step
  // Steps whose command did not fit the rotor bounds, where the writer knows them (the
  // reference runner; -1: not known to the recorder, in the plant's status instead).
  long saturated_steps = -1;
};

struct RunInfo {
  std::string scenario;          // scenario name
  std::string mode;              // "reference", "lockstep", "realtime"
  double dt = 0.0;               // [s]
  long last_step = 0;            // the scenario's last step
  double wall_time = 0;          // [s] from the first step recorded to the last
  double converge_within = 0.5;  // [m] a vehicle converged when its final |p_d - p| is within
};

// The summary JSON: the run (scenario, mode, dt, steps = the last step the scenario has,
// steps_flown = the steps between the first and the last recorded, wall time, real-time
// factor = steps_flown dt / wall time, complete: every vehicle recorded to the last step with
// nothing dropped, converged: every vehicle's final |p_d - p| within converge_within) and per
// vehicle its statistics, first_step, last_step, steps_recorded, steps_dropped, complete,
// converged.
nlohmann::json summary_json(const RunInfo& info, const std::vector<VehicleSummary>& vehicles);

// Writes summary_json() to `path` atomically (a temporary file beside it, flushed, renamed):
// a reader sees the old file or the whole new one. Throws std::runtime_error naming the path
// on failure.
void write_summary(const std::filesystem::path& path, const RunInfo& info,
                   const std::vector<VehicleSummary>& vehicles);

// Writes `text` to `path` as write_summary() does (temporary file, fsync, rename; the
// temporary created without following a symlink).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace quad
