// The recorder process's one object: the batched feeds it reads (record_<topic>:
// quad/runtime/record_feed.h) and the run's control topics, the recorder role
// (quad/monitor/recorder_service.h) that joins them into steps, and what it writes: the
// per-vehicle CSVs and summary.json in the reference runner's format, run.mcap (every sample
// as it came, the control topics and the events), events.jsonl, links.csv, the status file;
// the live views (terminal, web, Foxglove: run.mcap's channels as they are written) and,
// lock-step, recorder_progress for the plant's flow control.
//
// Lock-step, a feed that holds a vehicle at one step for 1 s while newer steps come gets a
// new reader (RecorderService::stalled_feeds), well within the plant's 3 s patience.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "QuadPubSubTypes.h"
#include "foxglove_tap.h"
#include "quad/cli/exit_code.h"
#include "quad/monitor/foxglove_server.h"
#include "quad/monitor/mcap_recording.h"
#include "quad/monitor/recorder_service.h"
#include "quad/monitor/recording.h"
#include "quad/runtime/startup.h"
#include "recorder_rules.h"
#include "recorder_setup.h"

namespace quad {

class Recorder {
 public:
  // Opens the outputs and the node; throws ConfigError (a folder or file it cannot write, a
  // bad deployment file) or DdsError.
  Recorder(const dds::ServiceOptions& opt, const RecorderOptions& ro);
  // Waits for its feeds, records until every vehicle is recorded to its last step or a stop
  // signal, and writes the outputs: the process's exit code.
  Exit run();

 private:
  // What the feeds did, for the status file.
  struct FeedCounts {
    long renewed = 0;  // readers re-created on a stalled feed (lock-step)
  };
  bool step();        // takes what arrived; true once every vehicle is recorded
  bool take_feeds();  // a turn of each feed; true when one may have more
  void housekeep();   // every 100 ms: flushes, events to run.mcap, renewal, silence
  void renew_stalled();
  template <class Msg>
  void record(const Msg& m, const std::vector<std::uint8_t>* cdr);  // cdr: as it came, or none
  void take_events();
  Exit finish(bool finished);
  void write_outputs(bool finished, double wall);
  void write_csv_from_mcap();  // csv_at_end_: every vehicle's CSV from the closed run.mcap

  const dds::ServiceOptions& opt_;
  const RecorderOptions& ro_;
  const dds::ServiceSetup S_;
  const McapTimes times_;
  const dds::WallClock clock_;  // the node's too (node_options)
  EventLog events_;             // outlives the node: DDS threads write to it
  LiveView live_;               // before the node: its events mark the dashboard from the start
  dds::Node node_;
  ControlFeeds control_;
  dds::Startup startup_;
  Source<quad_msgs::Estimate, quad_msgs::EstimateBatch, quad_msgs::EstimateBatchPubSubType>
      estimate_;
  Source<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointBatch,
         quad_msgs::AttitudeSetpointBatchPubSubType>
      setpoint_;
  Source<quad_msgs::Actuator, quad_msgs::ActuatorBatch, quad_msgs::ActuatorBatchPubSubType>
      actuator_;
  dds::Writer<quad_msgs::RecorderProgress> progress_;
  Source<quad_msgs::Truth, quad_msgs::TruthBatch, quad_msgs::TruthBatchPubSubType> truth_;
  // The measurements go to run.mcap only (the CSV row has the truth).
  Source<quad_msgs::Measurement, quad_msgs::MeasurementBatch, quad_msgs::MeasurementBatchPubSubType>
      measurement_;
  std::map<unsigned, std::unique_ptr<CsvWriter>> csv_;
  // The Foxglove server and run.mcap's tap into it (before the recording: they outlive it).
  std::unique_ptr<monitor::FoxgloveServer> foxglove_;
  std::unique_ptr<FoxgloveTap> foxglove_tap_;
  std::optional<dds::McapRecording> mcap_;
  std::optional<SceneFeed> scene_;  // in run.mcap (none without it, or with --scene-hz 0)
  LinksCsvWriter links_;
  const std::string me_;  // this monitor's name on recorder_progress
  monitor::RecorderService recorder_;
  std::optional<FaultDesk> desk_;
  std::unique_ptr<DashboardServer> dashboard_;
  SilenceWatch silence_;
  FeedCounts feeds_;
  double sim_t_ = 0.0;     // the newest step's time seen [s]
  long long t_start_ = 0;  // steady time the recording's wall time counts from [ns]
  long long next_housekeeping_ = 0;
  const bool csv_at_end_;  // the vehicle CSVs from run.mcap once it is closed (csv_at_end)
  // The process's CPU time [s] until its feeds matched (start-up), from then to run.mcap's
  // close (the flight's recording), and that of the CSVs written from it afterwards
  // (csv_at_end_): the second competes with the loop, the third comes once the loop is done.
  double cpu_startup_s_ = 0.0, cpu_recording_s_ = 0.0, cpu_csv_export_s_ = 0.0;
};

}  // namespace quad
