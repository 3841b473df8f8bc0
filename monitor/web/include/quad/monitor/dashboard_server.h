// The web dashboard's HTTP server (cpp-httplib, in its own threads): the page and its script,
// Chart.js from Debian's libjs-chart.js (never a CDN), the JSON endpoints, and server-sent
// events at 10 Hz.
//   GET /                             the page (monitor/web/static/index.html)
//   GET /charts.js, /app.js, /focus.js, /faults.js, /replay.js, /chart.js   its scripts; Chart.js
//   GET /api/fleet                    fleet summary (dashboard_json.h)
//   GET /api/vehicles/<id>/series     a vehicle's chart points (Figs. 2-6); ?since=T for those
//                                     after T [s], ?points=N for at most N (series_buffer.h)
//   GET /api/fleet/series?points=N    every vehicle's errors as the fleet's highest and median
//   GET /api/links/series             link health over time (timeline.h): ?vehicle=ID for that
//                                     vehicle's links, else the fleet's worst per role;
//                                     ?since=T, ?points=N
//   GET /api/marks?since=T            the run's events as marks on the time axis
//   GET /api/replay[?at=T]            a replay (quad_replay): the run and its cursor; at=T moves
//                                     the cursor, for every page open on it (404: live)
//   GET /events                       text/event-stream: the fleet summary every 100 ms
//   GET /api/faults                   the run's fault table (dashboard faults source)
//   POST /api/faults                  set a fault: a JSON object of quadctl fault set's fields
//                                     (quad/runtime/fault_request.h); answers the new table
//   POST /api/faults/clear            clear: {} every rule, or {topic[, reader, vehicle]}
// Every request's Host header must name this dashboard (host_allowed in dashboard_token.h:
// an IP literal, localhost, this machine's name, Config::hosts), or it gets 403 and nothing:
// a page of another site rebound to this address reads nothing.
// A write (POST) needs "Authorization: Bearer <token>" (dashboard_token.h) and, when the
// request has an Origin, the page's own; otherwise 401 or 403 and nothing changes. Reads are
// open to whoever reaches the bound address.
// No client can starve another or the flight: each connection is served by a thread of its
// own (up to max_threads; more wait their turn), at most max_event_clients event streams are
// open at once (one more is refused with 503 and Retry-After), a client that sends nothing
// or reads nothing is dropped after io_timeout_s, and the fleet summary is made at most once
// per event period for every client together (the monitor's view is locked that often, not
// once per client).
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "quad/monitor/fleet_monitor.h"

namespace httplib {
class Server;
}

namespace quad {

// What serving the dashboard on `bind` exposes: "" for a loopback address (127.0.0.0/8,
// localhost, ::1), else a warning to print naming the address, the port and what anyone who
// reaches it sees (the page has no authentication).
std::string dashboard_exposure(const std::string& bind, int port);

class DashboardServer {
 public:
  // The page's files, in web_dir (monitor/web/static): served at /<name>, index.html at /.
  static const std::vector<std::string>& page_files();
  struct Config {
    std::string bind = "127.0.0.1";  // localhost unless told otherwise
    int port = 0;
    std::filesystem::path web_dir;  // the page's files (kPageFiles)
    std::filesystem::path chart_js = "/usr/share/javascript/chart.js/chart.min.js";
    double event_period_s = 0.1;  // [s]: 10 Hz
    int max_event_clients = 64;   // open event streams at once
    int max_threads = 512;        // connections served at once
    double io_timeout_s = 2.0;    // [s] a read or write that waits longer drops the client
    std::string token;            // the write token; "" turns every write off (403)
    // Host names the page may be reached by besides IP literals, localhost and this
    // machine's host name (host_allowed, dashboard_token.h); any other Host: 403.
    std::vector<std::string> hosts;
  };
  // A write's answer: HTTP status and JSON body.
  struct Answer {
    int status = 200;
    std::string json;
  };
  struct Source {
    std::function<Snapshot()> snapshot;
    std::function<std::vector<SeriesPoint>(int id, double since)> series;
    std::function<std::vector<FleetPoint>(std::size_t buckets)> fleet_series;
    // vehicle -1: the fleet's series per role (Timeline::fleet_links)
    std::function<std::vector<LinkSeries>(int vehicle, double since)> link_series;
    std::function<std::vector<Mark>(double since)> marks;
    std::function<std::string()> faults;  // the fault table as JSON ("" : none: 404)
    // A replay's state as JSON, after moving its cursor to *at when at is not null (replay_model.h;
    // nullptr: not a replay: 404).
    std::function<std::string(const double* at)> replay;
    // A fault command: op "set" or "clear" with the request's JSON body (nullptr: none: 404).
    std::function<Answer(const std::string& op, const std::string& body)> fault_command;
  };
  // Reads the page files; throws std::runtime_error naming a missing one. Does not listen yet.
  DashboardServer(Config c, Source s);
  ~DashboardServer();
  // Binds and serves in a thread; throws std::runtime_error when the address cannot be bound.
  void start();
  void stop();
  // Event streams open now, and refused since the start.
  int event_clients() const { return event_clients_; }
  long events_refused() const { return events_refused_; }

 private:
  Config cfg_;
  Source src_;
  std::vector<std::pair<std::string, std::string>> page_files_;  // name, content
  std::string chart_js_;
  // The fleet summary as JSON text, made at most once per event period.
  std::string fleet_text();
  std::mutex fleet_mutex_;
  std::string fleet_cache_;
  std::chrono::steady_clock::time_point fleet_made_{};
  std::atomic<int> event_clients_{0};
  std::atomic<long> events_refused_{0};
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace quad
