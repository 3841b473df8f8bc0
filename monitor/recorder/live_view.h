// The recorder's live view: feeds the pure aggregation (quad/monitor/fleet_monitor.h) with complete
// samples and with the link reports of the loop's readers (link_report), and prints the
// terminal view
// (quad/monitor/terminal_view.h) every period: the table (screen cleared each time) on a terminal,
// a plain log line otherwise. Thread-safe: the web dashboard's threads read it while the DDS
// thread feeds it.
#pragma once

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "Quad.h"
#include "quad/dds/node.h"
#include "quad/monitor/fleet_monitor.h"
#include "quad/monitor/terminal_view.h"
#include "quad/process/process_log.h"

namespace quad {

class LiveView {
 public:
  enum class Mode { Table, Log, None };
  // `mode` auto|table|log|none (auto: table when `fd` is a terminal); `fd` is where the table
  // goes (log lines go to the process log).
  // `clock`: the wall clock of the aggregation's times (the process's, clock.h).
  LiveView(const std::string& mode, int fd, double period_s, const dds::WallClock& clock)
      : clock_(clock), fd_(fd), period_(period_s) {
    if (mode == "none")
      mode_ = Mode::None;
    else if (mode == "log")
      mode_ = Mode::Log;
    else if (mode == "table" || ::isatty(fd))
      mode_ = Mode::Table;
    else
      mode_ = Mode::Log;
    refresh_ = ::isatty(fd);
    colour_ = dds::colour_wanted(fd);  // NO_COLOR: the table's cells plain, still redrawn
  }

  void expect_vehicle(int id) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.expect_vehicle(id);
  }
  void add(int id, const VehicleSample& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.add(id, s);
  }
  void set_hosts(std::map<std::pair<std::string, int>, std::string> host_of) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.set_hosts(std::move(host_of));
  }
  void set_failsafe(int id, const std::string& phase, long entries) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.set_failsafe(id, phase, entries);
  }
  Snapshot snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return monitor_.snapshot(clock_.now_ns(), finished_);
  }
  std::vector<SeriesPoint> series(int id, double since) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return monitor_.series(id, since);
  }

  std::vector<FleetPoint> fleet_series(std::size_t buckets) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return monitor_.fleet_series(buckets);
  }
  // vehicle -1: the fleet's series per role.
  std::vector<LinkSeries> link_series(int vehicle, double since) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return vehicle < 0 ? monitor_.timeline().fleet_links(since)
                       : monitor_.timeline().links(vehicle, since);
  }
  std::vector<Mark> marks(double since) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return monitor_.timeline().marks(since);
  }
  // An event of the run (the event log's listener): a mark on the charts' time axis.
  void add_event(const std::string& topic, const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_.add_event(topic, text);
  }

  // A reader's link report; `event(topic, text)` is called (after the view's lock is
  // released) for every link whose deadline misses, liveliness losses, writer changes or
  // refused samples rose since its previous report.
  template <typename F>
  void report_links(const quad_msgs::LinkReport& r, F&& event) {
    const long long now = clock_.now_ns();
    const std::string reader = r.reader().to_string();
    std::vector<std::pair<std::string, std::string>> events;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const quad_msgs::LinkEntry& e : r.links()) report_link(reader, e, now, events);
    }
    for (const auto& [topic, text] : events) event(topic, text);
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
    const std::string text = (refresh_ ? "\033[H\033[2J" : "") + render_table(s, o);
    (void)!::write(fd_, text.data(), text.size());
  }

 private:
  void report_link(const std::string& reader, const quad_msgs::LinkEntry& e, long long now,
                   std::vector<std::pair<std::string, std::string>>& events) {
    LinkStats st;
    st.samples = e.samples();
    st.rate_hz = e.rate_hz();
    st.age_s = e.age_s();
    st.latency_p50_us = e.latency_p50_us();
    st.latency_p99_us = e.latency_p99_us();
    st.lost = e.lost();
    st.out_of_order = e.out_of_order();
    st.deadline_missed = e.deadline_missed();
    st.liveliness_lost = e.liveliness_lost();
    st.writer_changes = e.writer_changes();
    st.gap_max_s = e.gap_max_s();
    for (int k = 0; k < kRejectionKinds; ++k) st.rejected.by_kind[k] = e.rejected()[k];
    const std::string topic = e.topic().to_string();
    const int vehicle = static_cast<int>(e.vehicle_id());
    const LinkStats before = monitor_.report_link(topic, reader, vehicle, st, now);
    const std::string who = "vehicle " + std::to_string(vehicle) + " at " + reader + ": ";
    const auto total = [](long n) { return " (total " + std::to_string(n) + ")"; };
    if (st.deadline_missed > before.deadline_missed)
      events.emplace_back(topic, who + "requested deadline missed" + total(st.deadline_missed));
    if (st.liveliness_lost > before.liveliness_lost)
      events.emplace_back(topic, who + "writer lost liveliness" + total(st.liveliness_lost));
    if (st.writer_changes > before.writer_changes)
      events.emplace_back(
          topic, who + "samples from another writer (a failover)" + total(st.writer_changes));
    if (st.rejected.total() > before.rejected.total())
      events.emplace_back(topic, who + "refused samples (" + st.rejected.describe() + ")");
  }

  mutable std::mutex mutex_;
  FleetMonitor monitor_;
  bool finished_ = false;
  Mode mode_ = Mode::Log;
  dds::WallClock clock_;
  int fd_;
  double period_;
  bool colour_ = false;   // colours in the cells (colour_wanted)
  bool refresh_ = false;  // a terminal: each frame drawn over the last
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace quad
