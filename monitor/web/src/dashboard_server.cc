#include "quad/monitor/dashboard_server.h"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "quad/monitor/dashboard_json.h"

namespace quad {
namespace {

std::string read_file(const std::filesystem::path& p, const char* what) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read the dashboard's " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

DashboardServer::DashboardServer(Config c, Source s) : cfg_(std::move(c)), src_(std::move(s)) {
  index_html_ = read_file(cfg_.web_dir / "index.html", "page");
  app_js_ = read_file(cfg_.web_dir / "app.js", "script");
  chart_js_ = read_file(cfg_.chart_js, "Chart.js (Debian package libjs-chart.js)");
}

DashboardServer::~DashboardServer() { stop(); }

void DashboardServer::start() {
  server_ = std::make_unique<httplib::Server>();
  httplib::Server& svr = *server_;
  // SO_REUSEADDR only: cpp-httplib also sets SO_REUSEPORT, with which a second dashboard on
  // the same port binds too and the kernel splits the connections between the two.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // Every request in the log at debug level (`-l debug`), with the time it took to serve.
  static thread_local std::chrono::steady_clock::time_point t_request;
  svr.set_pre_routing_handler([](const httplib::Request&, httplib::Response&) {
    t_request = std::chrono::steady_clock::now();
    return httplib::Server::HandlerResponse::Unhandled;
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
  svr.Get("/", text(index_html_, "text/html; charset=utf-8"));
  svr.Get("/app.js", text(app_js_, "text/javascript"));
  svr.Get("/chart.js", text(chart_js_, "text/javascript"));
  svr.Get("/api/fleet", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(fleet_json(src_.snapshot()).dump(), "application/json");
  });
  svr.Get(R"(/api/vehicles/(\d+)/series)",
          [this](const httplib::Request& req, httplib::Response& res) {
            int id = 0;
            double since = -1.0;
            try {
              id = std::stoi(req.matches[1].str());
              if (req.has_param("since")) since = std::stod(req.get_param_value("since"));
            } catch (const std::exception&) {
              res.status = 400;
              res.set_content(R"({"error": "bad vehicle id or since"})", "application/json");
              return;
            }
            res.set_content(series_json(id, src_.series(id, since)).dump(), "application/json");
          });
  svr.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    // On a fixed schedule (not a sleep after each event), so the rate holds under load.
    auto next =
        std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    res.set_chunked_content_provider(
        "text/event-stream", [this, next](std::size_t, httplib::DataSink& sink) {
          const std::string msg = "data: " + fleet_json(src_.snapshot()).dump() + "\n\n";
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
