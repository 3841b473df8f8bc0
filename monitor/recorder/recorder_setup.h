// What the recorder process needs besides its service: its options, the batched feeds it
// reads, where each role runs (from a deployment file), the dashboard, and the report on the
// links between hosts at the end.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "QuadPubSubTypes.h"
#include "event_log.h"
#include "fault_desk.h"
#include "live_view.h"
#include "quad/dds/batch_cdr.h"
#include "quad/dds/node.h"
#include "quad/monitor/dashboard_server.h"
#include "quad/monitor/links_csv.h"
#include "quad/monitor/mcap_recording.h"
#include "quad/runtime/service.h"
#include "scene_feed.h"

namespace quad {

struct RecorderOptions {
  std::filesystem::path out_dir;
  long decimate = 1;
  bool no_csv = false;                    // no vehicle_<id>.csv
  std::string csv = "auto";               // live, end or auto (quad/cli/cli.h, add_csv_option)
  bool no_mcap = false;                   // no run.mcap (quad/monitor/mcap_recording.h)
  std::string mcap_compression = "zstd";  // zstd, lz4, none
  long window = 50;
  std::string view = "auto";
  int view_fd = 1;
  double view_period = 0.0;
  int http_port = 0;
  std::string http_bind = "127.0.0.1";
  std::vector<std::string> http_hosts;    // --http-host: names the page may be reached by
  std::filesystem::path http_token_file;  // "": make one, in OUT/dashboard.token
  std::filesystem::path deploy_path;
  int foxglove_port = 0;  // the Foxglove WebSocket server (0: none)
  std::string foxglove_bind = "127.0.0.1";
  double scene_hz = 30.0;  // the 3D scene's transforms per vehicle and second of flight (0: none)
  // The live view's refresh period: --view-period, or 0.2 s for the table and 2 s for lines.
  double period() const;
};
void add_recorder_options(CLI::App& app, RecorderOptions& o);

// One recorded topic: its batched feed (record_feed.h), sample by sample, each with its CDR
// as it came (quad/dds/batch_cdr.h), for run.mcap.
template <typename Msg, typename Batch, typename BatchPubSub>
class Source {
 public:
  Source(dds::Node& node, Mode mode, const std::string& feed_topic, const std::string& topic_class)
      : topic_(feed_topic),
        batches_(node.reader<Batch, dds::KeepCdr<BatchPubSub>>(
            feed_topic, dds::profile(mode, topic_class, false))) {}
  const std::string& topic() const { return topic_; }
  int matched() const { return batches_.status().matched.load(); }  // writers matched now
  // A new DDS reader in place of this one (Node::renew): for a feed that stopped delivering.
  void renew(dds::Node& node) { node.renew(batches_); }
  // Calls f(sample, cdr) on every sample of up to kBatchesPerTake batches that arrived, in
  // order; `cdr`: the sample's message alone, or nullptr where the batch's bytes could not be
  // cut (then serialize it). True when it took that many (more may be waiting): the recorder
  // takes its feeds in turns, so that one whose batches come as fast as it handles them does
  // not starve the others (whose histories would overflow meanwhile).
  static constexpr int kBatchesPerTake = 8;
  template <typename F>
  bool take_each(F&& f) {
    const std::size_t n = batches_.take_each(
        [&](const Batch& b) {
          // The reader's type support makes every sample a WithCdr (KeepCdr::createData).
          dds::BatchCdr<Msg> cut(static_cast<const dds::WithCdr<Batch>&>(b).cdr, b.samples());
          for (std::size_t i = 0; i < b.samples().size(); ++i) {
            const bool as_received = cut.sample(i, one_);
            ++(as_received ? cut_ : uncut_);
            f(b.samples()[i], as_received ? &one_ : nullptr);
          }
        },
        kBatchesPerTake);
    return n >= static_cast<std::size_t>(kBatchesPerTake);
  }
  // Samples handed out with their bytes as they came, and without (serialized again).
  long cut() const { return cut_; }
  long uncut() const { return uncut_; }

 private:
  std::string topic_;
  dds::Reader<Batch> batches_;
  std::vector<std::uint8_t> one_;  // the sample's message, reused
  long cut_ = 0, uncut_ = 0;
};

// The run's control topics the monitor shows and logs: who joined (process_ready), the faults
// in force, the failsafe's phases (plant_status) and the loop's link reports.
class ControlFeeds {
 public:
  // Where the control topics are recorded besides the event log and the live view.
  struct Sinks {
    dds::McapRecording* mcap = nullptr;  // run.mcap, if written
    LinksCsvWriter* links = nullptr;     // links.csv, if written
    std::uint64_t log_time = 0;          // [ns] their MCAP log time
    double t = 0.0;                      // [s] the newest step's simulation time (links.csv)
    FaultDesk* desk = nullptr;           // the dashboard's fault panel, if served
    SceneFeed* scene = nullptr;          // the 3D scene, if drawn (the failsafe's colour)
  };
  ControlFeeds(dds::Node& node, Mode mode);
  // Takes what arrived into the event log, the live view and the sinks.
  void take(EventLog& events, LiveView& live, const Sinks& sinks);

 private:
  dds::Reader<quad_msgs::ProcessReady> joined_;
  dds::Reader<quad_msgs::FaultTable> faults_;
  dds::Reader<quad_msgs::PlantStatus> plant_status_;
  dds::Reader<quad_msgs::LinkReport> link_reports_;
};

// (role, vehicle) -> host, from the run's deployment file (host_links.h); throws ConfigError.
std::map<std::pair<std::string, int>, std::string> hosts_of(const std::filesystem::path& deploy,
                                                            const dds::ServiceSetup& S);

// The web dashboard over the live view (and the fault table through `desk`, if given), started;
// nothing when the port is 0. Throws ConfigError.
std::unique_ptr<DashboardServer> start_dashboard(const RecorderOptions& o, LiveView& live,
                                                 FaultDesk* desk);

// Logs what the loop's links measured between hosts, and the clock check (host_links.h).
void log_host_links(const Snapshot& last);

// This monitor's name on recorder_progress: unique on a domain (name, host, pid).
std::string monitor_id(const std::string& name);

}  // namespace quad
