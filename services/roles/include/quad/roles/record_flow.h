// Lock-step flow control of the recording, in the plant: a vehicle runs at most `window`
// steps ahead of the slowest monitor recording it, so that no monitor falls out of the feeds'
// durable history and loses a step. Each monitor reports, per vehicle, the last step it has
// recorded (recorder_progress, keyed by monitor and vehicle; -1: nothing yet, sent as soon
// as it starts). A monitor that has not reported for `silent_after_s` is no longer waited for
// (it died, or it is hopelessly behind: it then reports its own lost steps); with no monitor
// reading the feed the loop runs free.
// std only (times are seconds on any steady clock, passed in), so it is unit-tested apart.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace quad::roles {

class RecordFlow {
 public:
  RecordFlow(long window, double silent_after_s)
      : window_(window), silent_after_s_(silent_after_s) {}

  // `monitor` has recorded `vehicle` up to `step` (-1: nothing yet), heard at `now_s`.
  void report(const std::string& monitor, unsigned vehicle, long step, double now_s) {
    Monitor& m = monitors_[monitor];
    long& r = m.recorded.emplace(vehicle, -1).first->second;
    if (step > r) r = step;
    m.heard_s = now_s;
    if (m.dropped) {
      m.dropped = false;
      events_.push_back(monitor + " reports again: waited for");
    }
  }

  // May `vehicle`, at step `k`, advance? `matched`: monitors reading the feed now.
  bool may_step(unsigned vehicle, long k, int matched, double now_s) {
    if (matched <= 0) return true;
    bool ok = true;
    for (auto& [name, m] : monitors_) {
      if (m.dropped) continue;
      if (now_s - m.heard_s > silent_after_s_) {
        m.dropped = true;
        ++drops_;
        events_.push_back(name + " silent for more than " + std::to_string(silent_after_s_) +
                          " s: no longer waited for");
        continue;
      }
      auto it = m.recorded.find(vehicle);
      const long r = it == m.recorded.end() ? -1 : it->second;
      if (k - r > window_) ok = false;
    }
    return ok;
  }

  // Times a monitor was no longer waited for.
  long drops() const { return drops_; }

  // What changed since the last call (monitors dropped or back), for the log.
  std::vector<std::string> take_events() {
    std::vector<std::string> out;
    out.swap(events_);
    return out;
  }

 private:
  struct Monitor {
    std::map<unsigned, long> recorded;  // vehicle -> last step recorded
    double heard_s = 0.0;
    bool dropped = false;
  };
  long window_;
  double silent_after_s_;
  std::map<std::string, Monitor> monitors_;
  std::vector<std::string> events_;
  long drops_ = 0;
};

}  // namespace quad::roles
