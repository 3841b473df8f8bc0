// The recorder's live view: feeds the pure aggregation (quad/fleet_monitor.h) with complete
// samples and with every arrival on the recorded topics, and prints the terminal view
// (quad/terminal_view.h) every period: the table (screen cleared each time) on a terminal,
// a plain log line otherwise. Thread-safe: the web dashboard's threads read it while the DDS
// thread feeds it.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "quad/dds/node.h"
#include "quad/fleet_monitor.h"
#include "quad/terminal_view.h"

namespace quad {

class LiveView {
 public:
  enum class Mode { Table, Log, None };
  // `mode` auto|table|log|none (auto: table when `fd` is a terminal); `fd` is where the table
  // goes (log lines go to the process log).
  LiveView(const std::string& mode, int fd, double period_s) : fd_(fd), period_(period_s) {
    if (mode == "none") mode_ = Mode::None;
    else if (mode == "log") mode_ = Mode::Log;
    else if (mode == "table" || ::isatty(fd)) mode_ = Mode::Table;
    else mode_ = Mode::Log;
    colour_ = ::isatty(fd);
  }

  void expect_vehicle(int id) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.expect_vehicle(id);
  }
  void add(int id, const VehicleSample& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.add(id, s);
  }
  Snapshot snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return monitor_.snapshot(dds::now_ns(), finished_);
  }
  std::vector<SeriesPoint> series(int id, double since) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return monitor_.series(id, since);
  }

  // An arrival on `topic` for `vehicle`.
  void arrived(const char* topic, unsigned vehicle, unsigned long long step, long long send_ns) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.link(topic, static_cast<int>(vehicle))
        .on_sample(static_cast<long>(step), send_ns, dds::now_ns());
  }

  // Renders if a period has passed since the last time; `final`: now, the run being over.
  void render(bool final = false) {
    if (final) {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = true;
    }
    if (mode_ == Mode::None) return;
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_ < std::chrono::duration<double>(period_)) return;
    last_ = now;
    const Snapshot s = snapshot();
    if (mode_ == Mode::Log) {
      spdlog::info("monitor: {}", render_log_line(s));
      return;
    }
    TerminalViewOptions o;
    o.colour = colour_;
    const std::string text = (colour_ ? "\033[H\033[2J" : "") + render_table(s, o);
    (void)!::write(fd_, text.data(), text.size());
  }

 private:
  mutable std::mutex mutex_;
  FleetMonitor monitor_;
  bool finished_ = false;
  Mode mode_ = Mode::Log;
  int fd_;
  double period_;
  bool colour_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace quad
