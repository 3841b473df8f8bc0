#include "quad/monitor/dashboard_server.h"

#include <httplib.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "growing_pool.h"
#include "quad/monitor/dashboard_json.h"
#include "quad/monitor/dashboard_token.h"

namespace quad {
namespace {

// cpp-httplib compresses an answer whose type is exactly "application/json" or
// "application/javascript", or any "text/...", with Brotli at its slowest quality when the
// browser accepts it: 1.5 s for a 400 kB series here, which froze the page's polling. With a
// charset parameter the JSON and the scripts go out uncompressed (the page is served on a
// loopback or a local network; the short page itself may stay compressed).
constexpr const char* kJson = "application/json; charset=utf-8";
constexpr const char* kScript = "application/javascript; charset=utf-8";

std::string read_file(const std::filesystem::path& p, const char* what) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read the dashboard's " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A query parameter as a number (`fallback` when absent); std::invalid_argument naming it
// when it is not one, or not finite.
double param(const httplib::Request& req, const char* name, double fallback) {
  if (!req.has_param(name)) return fallback;
  const std::string text = req.get_param_value(name);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(std::string(name) + "=" + text + ": not a number");
  return v;
}

// At most this many points a series (?points=N, clamped to [1, kMaxPoints]; 0: all).
constexpr double kMaxPoints = 10000;
std::size_t points_param(const httplib::Request& req) {
  const double n = param(req, "points", 0.0);
  if (n < 0) throw std::invalid_argument("points=" + req.get_param_value("points") + ": below 0");
  return static_cast<std::size_t>(std::min(n, kMaxPoints));
}

void bad_request(httplib::Response& res, const std::string& why) {
  res.status = 400;
  res.set_content(nlohmann::json{{"error", why}}.dump(), kJson);
}

}  // namespace

std::string dashboard_exposure(const std::string& bind, int port) {
  if (bind == "localhost" || bind == "::1" || bind.rfind("127.", 0) == 0) return "";
  const std::string where = bind == "0.0.0.0" || bind == "::" ? "every network of this machine"
                                                              : "the network of " + bind;
  return "the dashboard listens on " + bind + ":" + std::to_string(port) + ", open to " + where +
         ": anyone who reaches it sees every vehicle's state, errors and the run's hosts, "
         "without a password (the default, 127.0.0.1, keeps it on this machine)";
}

const std::vector<std::string>& DashboardServer::page_files() {
  static const std::vector<std::string> files = {"index.html", "charts.js", "app.js",
                                                 "focus.js",   "faults.js", "replay.js"};
  return files;
}

DashboardServer::DashboardServer(Config c, Source s) : cfg_(std::move(c)), src_(std::move(s)) {
  for (const std::string& f : page_files())
    page_files_.emplace_back(f, read_file(cfg_.web_dir / f, "page file"));
  chart_js_ = read_file(cfg_.chart_js, "Chart.js (Debian package libjs-chart.js)");
}

DashboardServer::~DashboardServer() { stop(); }

std::string DashboardServer::fleet_text() {
  std::lock_guard<std::mutex> lock(fleet_mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (fleet_cache_.empty() ||
      now - fleet_made_ >= std::chrono::duration<double>(0.5 * cfg_.event_period_s)) {
    fleet_cache_ = fleet_json(src_.snapshot()).dump();
    fleet_made_ = now;
  }
  return fleet_cache_;
}

void DashboardServer::start() {
  server_ = std::make_unique<httplib::Server>();
  httplib::Server& svr = *server_;
  const std::size_t max_threads = static_cast<std::size_t>(std::max(cfg_.max_threads, 4));
  svr.new_task_queue = [max_threads] { return new web_detail::GrowingPool(max_threads, 30.0); };
  const auto io = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::duration<double>(cfg_.io_timeout_s));
  svr.set_read_timeout(io);
  svr.set_write_timeout(io);
  svr.set_keep_alive_timeout(static_cast<time_t>(std::max(1.0, cfg_.io_timeout_s)));
  // SO_REUSEADDR only: cpp-httplib also sets SO_REUSEPORT, with which a second dashboard on
  // the same port binds too and the kernel splits the connections between the two.
  auto listener = std::make_shared<socket_t>(INVALID_SOCKET);
  svr.set_socket_options([listener](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    *listener = sock;
  });
  // Every request in the log at debug level (`-l debug`), with the time it took to serve.
  static thread_local std::chrono::steady_clock::time_point t_request;
  std::vector<std::string> names = cfg_.hosts;
  char me[256] = {};
  if (::gethostname(me, sizeof me - 1) == 0 && me[0]) names.emplace_back(me);
  if (cfg_.bind != "0.0.0.0" && cfg_.bind != "::") names.push_back(cfg_.bind);
  svr.set_pre_routing_handler([names](const httplib::Request& req, httplib::Response& res) {
    t_request = std::chrono::steady_clock::now();
    if (host_allowed(req.get_header_value("Host"), names))
      return httplib::Server::HandlerResponse::Unhandled;
    res.status = 403;
    res.set_content(nlohmann::json{{"error", "Host '" + req.get_header_value("Host") +
                                                 "' is not this dashboard's name (to reach it "
                                                 "by that name: --http-host NAME)"}}
                        .dump(),
                    kJson);
    return httplib::Server::HandlerResponse::Handled;
  });
  svr.set_logger([](const httplib::Request& req, const httplib::Response& res) {
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_request)
            .count();
    spdlog::debug("http {} {} {} from {}:{}: {} ({} bytes, {:.1f} ms)", req.method, req.path,
                  req.params.empty()
                      ? ""
                      : "?" + req.params.begin()->first + "=" + req.params.begin()->second,
                  req.remote_addr, req.remote_port, res.status, res.body.size(), ms);
  });
  const auto text = [](const std::string& body, const char* type) {
    return [body, type](const httplib::Request&, httplib::Response& res) {
      res.set_content(body, type);
    };
  };
  for (const auto& [name, content] : page_files_) {
    const bool html = name.size() > 5 && name.compare(name.size() - 5, 5, ".html") == 0;
    svr.Get(name == "index.html" ? "/" : "/" + name,
            text(content, html ? "text/html; charset=utf-8" : kScript));
  }
  svr.Get("/chart.js", text(chart_js_, kScript));
  svr.Get("/api/fleet", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(fleet_text(), kJson);
  });
  svr.Get(R"(/api/vehicles/(\d+)/series)", [this](const httplib::Request& req,
                                                  httplib::Response& res) {
    try {
      const int id = std::stoi(req.matches[1].str());
      const auto points = decimate(src_.series(id, param(req, "since", -1.0)), points_param(req));
      res.set_content(series_json(id, points).dump(), kJson);
    } catch (const std::exception& e) {
      bad_request(res, e.what());
    }
  });
  svr.Get("/api/fleet/series", [this](const httplib::Request& req, httplib::Response& res) {
    try {
      const std::size_t n = points_param(req);
      const auto points =
          src_.fleet_series ? src_.fleet_series(n == 0 ? 1000 : n) : std::vector<FleetPoint>{};
      res.set_content(fleet_series_json(points).dump(), kJson);
    } catch (const std::exception& e) {
      bad_request(res, e.what());
    }
  });
  svr.Get("/api/links/series", [this](const httplib::Request& req, httplib::Response& res) {
    try {
      const double vehicle = param(req, "vehicle", -1.0);
      if (vehicle != -1.0 && (vehicle < 0 || vehicle != std::floor(vehicle)))
        throw std::invalid_argument("vehicle=" + req.get_param_value("vehicle") +
                                    ": not a vehicle id");
      const auto links =
          src_.link_series ? src_.link_series(static_cast<int>(vehicle), param(req, "since", -1.0))
                           : std::vector<LinkSeries>{};
      res.set_content(link_series_json(links, points_param(req)).dump(), kJson);
    } catch (const std::exception& e) {
      bad_request(res, e.what());
    }
  });
  svr.Get("/api/marks", [this](const httplib::Request& req, httplib::Response& res) {
    try {
      const auto marks = src_.marks ? src_.marks(param(req, "since", -1.0)) : std::vector<Mark>{};
      res.set_content(marks_json(marks).dump(), kJson);
    } catch (const std::exception& e) {
      bad_request(res, e.what());
    }
  });
  svr.Get("/api/replay", [this](const httplib::Request& req, httplib::Response& res) {
    if (!src_.replay) {
      res.status = 404;
      res.set_content(R"({"error": "a live run, not a replay"})", kJson);
      return;
    }
    try {
      const double at = param(req, "at", 0.0);
      res.set_content(src_.replay(req.has_param("at") ? &at : nullptr), kJson);
      if (req.has_param("at")) {  // the fleet as of the new cursor, not the cached one
        std::lock_guard<std::mutex> lock(fleet_mutex_);
        fleet_cache_.clear();
      }
    } catch (const std::exception& e) {
      bad_request(res, e.what());
    }
  });
  svr.Get("/api/faults", [this](const httplib::Request&, httplib::Response& res) {
    const std::string table = src_.faults ? src_.faults() : "";
    if (table.empty()) {
      res.status = 404;
      res.set_content(R"({"error": "this dashboard has no fault table"})", kJson);
      return;
    }
    res.set_content(table, kJson);
  });
  for (const char* op : {"set", "clear"}) {
    const std::string path =
        std::string("/api/faults") + (op == std::string("set") ? "" : "/clear");
    svr.Post(path, [this, op](const httplib::Request& req, httplib::Response& res) {
      const int refused =
          write_refusal(cfg_.token, req.get_header_value("Authorization"),
                        req.get_header_value("Origin"), req.get_header_value("Host"));
      if (refused != 0) {
        res.status = refused;
        if (refused == 401) res.set_header("WWW-Authenticate", "Bearer");
        const char* why = refused == 401
                              ? "a write needs Authorization: Bearer <token> (OUT/dashboard.token)"
                              : "writing is off here, or the request comes from another page";
        res.set_content(nlohmann::json{{"error", why}}.dump(), kJson);
        return;
      }
      if (!src_.fault_command) {
        res.status = 404;
        res.set_content(R"({"error": "this dashboard has no fault table"})", kJson);
        return;
      }
      const Answer a = src_.fault_command(op, req.body);
      res.status = a.status;
      res.set_content(a.json, kJson);
    });
  }
  svr.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    if (++event_clients_ > cfg_.max_event_clients) {
      --event_clients_;
      ++events_refused_;
      res.status = 503;
      res.set_header("Retry-After", "5");
      res.set_content("too many live views open (" + std::to_string(cfg_.max_event_clients) +
                          "): try again later\n",
                      "text/plain");
      return;
    }
    // Counted until the stream ends (the provider's releaser runs then, however it ends).
    auto slot = std::shared_ptr<void>(nullptr, [this](void*) { --event_clients_; });
    res.set_header("Cache-Control", "no-cache");
    // On a fixed schedule (not a sleep after each event), so the rate holds under load.
    auto next =
        std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    res.set_chunked_content_provider(
        "text/event-stream", [this, next, slot](std::size_t, httplib::DataSink& sink) {
          const std::string msg = "data: " + fleet_text() + "\n\n";
          if (!sink.write(msg.data(), msg.size())) return false;
          *next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(cfg_.event_period_s));
          const auto now = std::chrono::steady_clock::now();
          if (*next < now) *next = now;  // late: do not burst to catch up
          std::this_thread::sleep_until(*next);
          return server_ && server_->is_running();
        });
  });
  if (!svr.bind_to_port(cfg_.bind.c_str(), cfg_.port))
    throw std::runtime_error("dashboard: cannot listen on " + cfg_.bind + ":" +
                             std::to_string(cfg_.port) + " (in use, or not an address here?)");
  // cpp-httplib listens with a backlog of 5: a burst of connections (a page's reloads, many
  // clients at once) overflowed it and clients waited a second for a SYN retry. Linux takes
  // a second listen() as a new backlog.
  if (*listener != INVALID_SOCKET) ::listen(*listener, SOMAXCONN);
  thread_ = std::thread([this] {
    // Returns at stop(), or early if accept() failed: then the port no longer answers.
    const bool stopped_cleanly = server_->listen_after_bind();
    if (!stopped_cleanly)
      spdlog::error("dashboard: stopped listening on {}:{} (accept failed: {})", cfg_.bind,
                    cfg_.port, std::strerror(errno));
  });
}

void DashboardServer::stop() {
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace quad
