// links.csv: the health of every link of the run over time, one row per link per report (each
// reading process reports its links about once a second: quad/dds/link_meter.h). A link is a
// (topic, reading process, vehicle). A LineFile (line_file.h): never torn, written as it goes.
//   t           the run's simulation time when the report came [s] (the newest step's)
//   wall_ns     the report's send stamp [ns since the epoch]
//   topic, reader, vehicle
//   samples     taken so far;  rate_hz over the last second
//   latency_p50_us, latency_p99_us   send stamp to take, over the last 512 samples
//   lost, out_of_order, deadline_missed, liveliness_lost, writer_changes, refused: counts so far
//   gap_max_s   the longest time between two arrivals so far [s]
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "quad/monitor/line_file.h"

namespace quad {

struct LinkRow {
  double t = 0.0;
  long long wall_ns = 0;
  std::string topic, reader;
  unsigned vehicle = 0;
  long long samples = 0;
  double rate_hz = 0.0, latency_p50_us = 0.0, latency_p99_us = 0.0;
  long long lost = 0, out_of_order = 0, deadline_missed = 0, liveliness_lost = 0,
            writer_changes = 0, refused = 0;
  double gap_max_s = 0.0;
};

// The header of links.csv, in column order.
const std::vector<std::string>& link_columns();

class LinksCsvWriter {
 public:
  // Creates (truncates) `path`; RecordingWriteError naming it when it cannot.
  explicit LinksCsvWriter(const std::filesystem::path& path);
  void write(const LinkRow& r);
  void flush_if_due() { file_.flush_if_due(); }
  void close() { file_.close(); }

 private:
  LineFile file_;
};

}  // namespace quad
