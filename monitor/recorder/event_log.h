// The monitor's event log: <out>/events.jsonl, one JSON object a line: {"wall_ns", "topic",
// "event"}, for the status events of its DDS endpoints (matches gained and lost, i.e.
// processes joining and leaving; deadline misses; liveliness changes; incompatible QoS; lost
// samples) and the processes announcing themselves ready. Called from DDS threads. Lost
// samples, deadline misses and liveliness changes of a topic are written at most once a second,
// with the count of those left out.
#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quad/dds/clock.h"
#include "quad/dds/node.h"
#include "quad/runtime/service.h"

namespace quad {

class EventLog {
 public:
  using Listener = std::function<void(const std::string& topic, const std::string& event)>;
  // `clock`: the wall clock of the stamps (the process's, clock.h). `keep`: keep_lines() from
  // the first event on; `listener`: set_listener(), before the first event.
  EventLog(const std::filesystem::path& file, const dds::WallClock& clock, bool keep = false,
           Listener listener = {})
      : keep_(keep), out_(file), path_(file), clock_(clock), listener_(std::move(listener)) {
    if (!out_) throw dds::ConfigError(file.string() + ": cannot write the event log");
  }

  void add(const std::string& topic, const std::string& event) {
    if (write(topic, event) && listener_) listener_(topic, event);
  }
  // Called with every event written, after the log's lock is released (the dashboard's
  // marks: LiveView::add_event). Set before the first event.
  void set_listener(Listener f) { listener_ = std::move(f); }
  // Keep each line written from now on for take_lines() (the MCAP recording's /events).
  void keep_lines() {
    std::lock_guard<std::mutex> lock(mutex_);
    keep_ = true;
  }
  // Calls f on each line kept since the last call, in order (on the caller's thread).
  template <typename F>
  void take_lines(F&& f) {
    std::vector<std::string> lines;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lines.swap(kept_);
    }
    for (const std::string& l : lines) f(l);
  }
  bool failed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return failed_;
  }

 private:
  // Writes the event's line unless its kind is being thinned; whether it wrote it.
  bool write(const std::string& topic, const std::string& event) {
    const long long now = clock_.now_ns();
    std::lock_guard<std::mutex> lock(mutex_);
    nlohmann::json j = {{"wall_ns", now}, {"topic", topic}, {"event", event}};
    // Kinds that can come at the sample rate are thinned; matches and joins never are.
    for (const char* bursty : {"samples lost", "requested deadline missed", "liveliness changed"}) {
      if (event.rfind(bursty, 0) != 0) continue;
      Burst& b = bursts_[topic + "|" + bursty];
      if (now - b.last_ns < 1000000000LL) {
        ++b.suppressed;
        return false;
      }
      if (b.suppressed > 0) j["suppressed_before"] = b.suppressed;
      b = {now, 0};
    }
    const std::string line = j.dump();
    out_ << line << '\n';
    out_.flush();
    if (keep_) kept_.push_back(line);
    // Called on DDS threads: never throw there; say it once, and the recorder's end reports it.
    if (!out_ && !failed_) {
      failed_ = true;
      spdlog::error("{}: write failed; later events are lost", path_.string());
    }
    return true;
  }

  struct Burst {
    long long last_ns = -2000000000LL;
    long suppressed = 0;
  };
  mutable std::mutex mutex_;
  bool failed_ = false;
  bool keep_ = false;
  std::vector<std::string> kept_;
  std::ofstream out_;
  std::filesystem::path path_;
  dds::WallClock clock_;
  std::map<std::string, Burst> bursts_;
  Listener listener_;
};

}  // namespace quad
