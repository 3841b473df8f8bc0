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

#include "quad/monitor/metrics.h"

namespace quad {

// A recording file could not be written (a full disk, an I/O error, a symlink in the way).
class RecordingWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The recorder's exit status when it stopped on one: its launcher ends the run (exit 1).
inline constexpr int kExitRecordingFailed = 6;

// Header of the per-vehicle CSV, in column order.
const std::vector<std::string>& csv_columns();

// A per-vehicle CSV that a reader never sees torn: lines are buffered whole and written with
// write(2) when the buffer holds kFlushBytes or the oldest unwritten line is kFlushSeconds
// old (checked on each write and by flush_if_due()), so after a SIGKILL the file ends on a
// whole line, at most that much behind - unless the kill lands inside a write(2), which
// Linux may cut at a page; trim_torn_line() (the launcher calls it when its recorder was
// killed) then removes the part line. The file is created without following a symlink
// (O_NOFOLLOW: a planted link is refused, not written through). A failed write (a full disk)
// throws at once, naming the path and the reason, and cuts the file back to its last whole
// line so that what was written stays readable.
class CsvWriter {
 public:
  static constexpr std::size_t kFlushBytes = 64 * 1024;
  static constexpr double kFlushSeconds = 0.5;

  // Creates (truncates) `path`; keeps a sample when step % decimation == 0. Throws
  // std::runtime_error naming the path when it cannot be written.
  CsvWriter(const std::filesystem::path& path, long decimation);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void write(const VehicleSample& s);
  // Writes the buffered lines if the oldest is kFlushSeconds old.
  void flush_if_due();
  // Writes what is buffered.
  void flush();
  // Flushes, syncs and closes; throws on a write error (disk full, ...).
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  void write_out();
  std::filesystem::path path_;
  long decimation_;
  int fd_ = -1;
  long long written_ = 0;     // bytes in the file, all whole lines
  std::string buffer_;        // whole lines not yet written
  long long oldest_ns_ = -1;  // steady time of the oldest buffered line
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
