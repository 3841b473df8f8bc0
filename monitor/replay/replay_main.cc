// quad_replay: a finished run in the dashboard's page (replay_model.h), with a time slider:
// quad_replay RUN_DIR|RUN.mcap --http PORT. Read-only: the page's fault panel is off. Serves
// until SIGINT or SIGTERM (exit 0); exit 1 for a damaged file, 2 for bad input (options, no such
// file, a port that cannot be bound).
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "quad/cli/cli.h"
#include "quad/monitor/dashboard_server.h"
#include "quad/monitor/mcap_reader.h"
#include "quad/process/process_log.h"
#include "quad/runtime/service.h"
#include "replay_model.h"

namespace fs = std::filesystem;
using namespace quad;

namespace {

DashboardServer::Source source_of(ReplayModel& m) {
  DashboardServer::Source s;
  s.snapshot = [&m] { return m.snapshot(); };
  s.series = [&m](int id, double since) { return m.series(id, since); };
  s.fleet_series = [&m](std::size_t buckets) { return m.fleet_series(buckets); };
  s.link_series = [&m](int vehicle, double since) { return m.link_series(vehicle, since); };
  s.marks = [&m](double since) { return m.marks(since); };
  s.replay = [&m](const double* at) {
    if (at) m.seek(*at);
    return m.info().dump();
  };
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "quad_replay: a finished run's recording (its run.mcap) in the dashboard's page, with a "
      "time slider.\nExit 0 when stopped (Ctrl-C, SIGTERM); 1: a damaged file; 2: bad input."};
  quad::cli::add_version(app);
  fs::path run;
  DashboardServer::Config dc;
  dc.port = 8080;
  std::string log_level = "info";
  app.add_option("run", run, "the run folder (its run.mcap) or an .mcap file")->required();
  app.add_option("--http", dc.port, "the TCP port of the page")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  app.add_option("--http-bind", dc.bind,
                 "address the page listens on (default localhost only; 0.0.0.0: all)")
      ->check(quad::cli::ip_address())
      ->capture_default_str();
  app.add_option(
      "--http-host", dc.hosts,
      "a host name the page may be reached by (besides IP addresses, localhost and this machine's "
      "name; any other Host header is refused, against DNS rebinding); repeatable");
  quad::cli::add_log_level_option(app, log_level);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  quad::dds::setup_process_log("replay");
  spdlog::set_level(spdlog::level::from_str(log_level));
  quad::dds::install_stop_handlers();

  std::unique_ptr<ReplayModel> model;
  try {
    spdlog::info("reading {}", run.string());
    const auto t0 = std::chrono::steady_clock::now();
    model = std::make_unique<ReplayModel>(run);
    const nlohmann::json info = model->info();
    spdlog::info("{}: {} vehicle(s), {} steps to t = {:.3f} s ({}), read in {:.2f} s{}",
                 info["path"].get<std::string>(), info["vehicles"].get<std::size_t>(),
                 info["steps"].get<std::size_t>(), model->t_end(), info["mode"].get<std::string>(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                 info["complete"].get<bool>() ? ""
                                              : "; the file stops early (its recorder was "
                                                "killed?): what is whole in it");
  } catch (const mcap::ReadError& e) {
    spdlog::error("{}", e.what());
    return code(Exit::Failed);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return code(Exit::BadInput);
  }
  dc.web_dir = quad::dds::data_dir() / "web";
  if (const std::string w = dashboard_exposure(dc.bind, dc.port); !w.empty()) spdlog::warn("{}", w);
  try {
    DashboardServer server(dc, source_of(*model));
    server.start();
    spdlog::info("replay on http://{}:{}/ (Ctrl-C ends it)", dc.bind, dc.port);
    while (!quad::dds::stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  } catch (const std::runtime_error& e) {
    spdlog::error("{}", e.what());
    return code(Exit::BadInput);
  }
  spdlog::info("stopped");
  return code(Exit::Ok);
}
