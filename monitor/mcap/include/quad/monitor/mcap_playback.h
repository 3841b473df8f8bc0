// A run read back from its run.mcap (the channels of quad/monitor/mcap_recording.h): each vehicle's
// steps joined from /vehicle_<id>/truth, estimate, attitude_setpoint and actuator as the recorder
// joins them (quad/monitor/sample_assembler.h), in step order; /links as the rows of links.csv
// (quad/monitor/links_csv.h); /events as the lines of events.jsonl. So the CSVs of a run can be
// made again from its MCAP alone, equal to the ones its recorder wrote (quad_mcap_csv;
// tests/programs/test_mcap_csv.sh), also from a file whose recorder was killed (every whole chunk
// of it).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/links_csv.h"
#include "quad/monitor/mcap_reader.h"

namespace quad::dds {

struct PlaybackSinks {
  std::function<void(unsigned id, const VehicleSample&)> sample;  // per vehicle, step order
  std::function<void(const LinkRow&)> link;                       // in file order
  std::function<void(const std::string& json)> event;             // in file order
};

struct PlaybackResult {
  mcap::ReadResult read;
  mcap::Metadata run;  // the "run" metadata record (scenario, mode, dt, log_time)
  struct Vehicle {
    long steps = 0;    // whole steps handed out
    long dropped = 0;  // steps some of whose messages are not in the file
  };
  std::map<unsigned, Vehicle> vehicles;
  long link_rows = 0, events = 0;
};

// The same read one record of the file at a time (a chunk: every message in it), the sinks
// called as it goes: a run of any length in bounded memory (the steps still incomplete, at most
// a window of 4096 a vehicle). next() returns false at the end, where the steps left incomplete
// are handed out and result() is whole. Throws as play_mcap does.
class McapPlayback {
 public:
  McapPlayback(const std::filesystem::path& path, PlaybackSinks sinks);
  ~McapPlayback();
  McapPlayback(const McapPlayback&) = delete;
  McapPlayback& operator=(const McapPlayback&) = delete;
  bool next();
  const PlaybackResult& result() const;  // so far; whole once next() returned false

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// Reads `path` through: throws mcap::ReadError naming the file for damage, a channel of an
// unknown type, or a message that does not decode as its schema's type.
PlaybackResult play_mcap(const std::filesystem::path& path, const PlaybackSinks& sinks);

}  // namespace quad::dds
