// The recorder's rules that need no DDS: the times of a sample in run.mcap, when the vehicle
// CSVs are written, and the warning of a recorder that hears nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "quad/roles/startup_gate.h"

namespace quad {

// run.mcap's times of one recorded sample.
//   log time:     lock-step, the sample's simulation time t [s] as ns (two runs of one
//                 scenario give the same timeline); real time, when it was received on the
//                 wall clock [ns since the epoch]
//   publish time: the sample's send stamp [ns], or the log time when it has none (0)
// Only the steps that are multiples of `decimate` are written (--decimate).
struct McapTimes {
  bool lockstep = true;
  long decimate = 1;

  std::uint64_t log_time(double t_s, long long wall_ns) const;
  static std::uint64_t publish_time(long long sent_ns, std::uint64_t log_time);
  bool records(unsigned long long step) const;
};

// When the vehicle CSVs are written, for --csv `mode` (auto, live, end) and a fleet of
// `vehicles`: true, from run.mcap once the run has ended (quad/monitor/mcap_playback.h, the
// same lines, tests/integration/test_csv_at_end.sh); false, a line as each step is recorded.
// auto: at the end above kCsvLiveMaxVehicles, where the recorder, one process for the whole
// fleet, no longer keeps up in real time on two cores with the CSV's number formatting (about
// a fifth of its CPU, docs/performance.md). No run.mcap (`mcap` false): live, whatever the mode
// (end without one is refused before: recorder_setup.h).
inline constexpr std::size_t kCsvLiveMaxVehicles = 128;
bool csv_at_end(const std::string& mode, std::size_t vehicles, bool mcap);

// A recorder that hears nothing says so 5 s after it started listening and every 10 s after
// (a process started by hand beside a run would otherwise wait silently); it stays quiet from
// the first truth sample on.
class SilenceWatch {
 public:
  // Where the recorder listens, for the warning's hint.
  struct Context {
    std::string topic;              // the feed it waits on
    int domain = 0;                 // --domain
    std::string run_id;             // --run-id
    bool udp_off_loopback = false;  // --udp-only without --localhost-only
  };
  // A warning due now.
  struct Silence {
    double waited_s;  // since listening began
    int matched;      // writers of the feed matched
    std::string message(const Context& where) const;
  };

  explicit SilenceWatch(long long listen_ns) : listen_ns_(listen_ns) {}

  void on_truth(long long now_ns);
  // The warning due at `now_ns`, with `matched` writers on the feed; none once a truth came.
  std::optional<Silence> check(long long now_ns, int matched);

  double first_truth_s() const { return first_truth_s_; }  // after listening began; -1: none
  long notes() const { return notes_; }                    // warnings given

 private:
  long long listen_ns_;
  double first_truth_s_ = -1.0;
  long notes_ = 0;
  roles::StartupGate gate_{1e300};  // notes only: it never gives up
};

}  // namespace quad
