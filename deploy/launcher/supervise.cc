#include "supervise.h"

#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <thread>

#include "quad/monitor/recording.h"
#include "quad/runtime/service.h"

namespace quad::launch {

using quad::dds::stop_requested;

SuperviseResult supervise(std::vector<Child>& children, const SupervisePolicy& p,
                          const std::function<void()>& poll) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  bool failed = false, monitor_failed = false, plants_done_logged = false;
  std::string failed_over;  // primaries that died with a standby flying on
  double plants_done_at = -1.0;
  // Exit status 3: the child's start-up did not complete (quad::dds::StartupIncomplete).
  const auto startup_incomplete = [](const Child& c) {
    return WIFEXITED(c.status) && WEXITSTATUS(c.status) == code(Exit::StartupIncomplete);
  };
  bool have_plants = false;
  for (const auto& c : children) have_plants |= c.role == Role::Plant;
  while (true) {
    poll();
    if (stop_requested()) {
      spdlog::warn("interrupted: stopping {} children", children.size());
      stop_all(children, std::chrono::milliseconds(5000));
      return {130, false, "", elapsed()};
    }
    for (auto& c : children)
      if (!c.started && elapsed() >= c.start_delay_s) {
        start(c);
        c.started_s = elapsed();
        spdlog::info("started {} (pid {})", c.name, c.pid);
        std::string cmd;
        for (const auto& arg : c.argv) cmd += (cmd.empty() ? "" : " ") + arg;
        spdlog::debug("{}: {}", c.name, cmd);
      }
    for (Child* c : reap(children)) {
      if (c->role == Role::Discovery && c->term_sent) {
        spdlog::info("discovery server stopped");
      } else if (exited_ok(*c)) {
        spdlog::info("{} finished (cpu {:.2f} s, peak memory {:.1f} MiB)", c->name, c->cpu_s,
                     static_cast<double>(c->max_rss_kb) / 1024.0);
      } else if (startup_incomplete(*c) && c->startup_restarts < p.startup_retries &&
                 !c->term_sent) {
        ++c->startup_restarts;
        spdlog::warn(
            "{}: its start-up did not complete in {:.0f} s (log: {}): starting it again "
            "in 0.5 s ({} of {}, --startup-retries)",
            c->name, p.match_timeout_s, c->log.string(), c->startup_restarts, p.startup_retries);
        c->started = c->exited = false;
        c->start_delay_s = elapsed() + 0.5;
      } else if (p.respawn > 0 && c->restarts < p.respawn && !c->term_sent &&
                 is_controller(c->role)) {
        ++c->restarts;
        spdlog::error("{} {} (log: {}): restarting it in 0.5 s ({} of {})", c->name,
                      describe_exit(c->status), c->log.string(), c->restarts, p.respawn);
        c->started = c->exited = false;
        c->start_delay_s = elapsed() + 0.5;
      } else if (p.standby && c->role == Role::Attitude && !c->term_sent &&
                 c->name.find("standby") == std::string::npos) {
        spdlog::error("{} {} (log: {}): its hot standby flies on", c->name,
                      describe_exit(c->status), c->log.string());
        failed_over += (failed_over.empty() ? "" : ", ") + c->name;
      } else if (c->role == Role::Recorder && !c->term_sent &&
                 !(WIFEXITED(c->status) &&
                   (WEXITSTATUS(c->status) == 2 ||
                    WEXITSTATUS(c->status) == code(Exit::RecordingFailed)))) {
        // The monitor is outside the loop: the flight goes on without it (the plants stop
        // waiting for it once it has been silent for 3 s: record_flow.h), but the run reports
        // failure. A monitor that exits 2 (bad configuration, e.g. a --http port in use) or 6
        // (it could not write the recording: a full disk) fails all.
        spdlog::error("{} {} (log: {}): the flight goes on without a recording", c->name,
                      describe_exit(c->status), c->log.string());
        monitor_failed = true;
      } else {
        const std::string why = last_error(c->log);
        spdlog::error("{} {} (log: {}){}{}", c->name, describe_exit(c->status), c->log.string(),
                      why.empty() ? "" : ": ", why);
        failed = true;
      }
    }
    if (failed) {
      spdlog::error("stopping the other processes");
      stop_all(children, std::chrono::milliseconds(3000));
      return {1, false, "", elapsed()};
    }
    // The run's end: here, its plants are done; on a host without plants, the first of its
    // processes finished by itself. The discovery server runs until the others are done.
    bool all_done = true, plants_done = have_plants, one_done = false;
    for (const auto& c : children) {
      if (c.role == Role::Discovery) continue;
      all_done &= c.exited;
      if (c.role == Role::Plant) plants_done &= c.exited;
      one_done |= c.exited && exited_ok(c) && c.role != Role::Launcher;
    }
    if (!have_plants) plants_done = one_done;
    if (all_done) {
      for (auto& c : children)
        if (c.role == Role::Discovery) send_term(c);
      stop_all(children, std::chrono::milliseconds(2000));
      break;
    }
    if (plants_done && !plants_done_logged) {
      plants_done_logged = true;
      plants_done_at = elapsed();
      spdlog::info("{} finished after {:.2f} s; waiting for the others",
                   have_plants ? "plant(s)" : "a process", plants_done_at);
    }
    // Once the plants are done the others have at most a few seconds to finish by themselves
    // (in real time a lost last sample would keep them waiting): then they are stopped.
    // Other hosts' launchers (--all) end by themselves, within their own limits.
    if (plants_done && elapsed() - plants_done_at > 3.0)
      for (auto& c : children)
        if (c.role != Role::Recorder && c.role != Role::Launcher) send_term(c);
    if (plants_done && elapsed() - plants_done_at > 6.0)
      for (auto& c : children)
        if (c.role != Role::Launcher) send_term(c);
    if (elapsed() > p.timeout_s) {
      spdlog::error("run not finished after {} s (--timeout): stopping", p.timeout_s);
      stop_all(children, std::chrono::milliseconds(3000));
      return {1, false, "", elapsed()};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {-1, monitor_failed, failed_over, elapsed()};
}

nlohmann::json launch_status(const std::vector<Child>& children, const SuperviseResult& run,
                             int exit_code) {
  nlohmann::json cs = nlohmann::json::array();
  int startup_restarts = 0;
  for (const Child& c : children) {
    startup_restarts += c.startup_restarts;
    const bool code = c.exited && WIFEXITED(c.status);
    const bool killed = c.exited && WIFSIGNALED(c.status);
    cs.push_back({{"name", c.name},
                  {"role", to_string(c.role)},
                  {"started", c.started},
                  {"exited", c.exited},
                  {"exit_code", code ? nlohmann::json(WEXITSTATUS(c.status)) : nlohmann::json()},
                  {"signal", killed ? nlohmann::json(WTERMSIG(c.status)) : nlohmann::json()},
                  {"restarts", c.restarts},
                  {"startup_restarts", c.startup_restarts},
                  {"started_s", c.started_s},
                  {"cpu_s", c.cpu_s},
                  {"max_rss_kb", c.max_rss_kb}});
  }
  return {{"exit_code", exit_code},
          {"elapsed_s", run.elapsed_s},
          {"monitor_failed", run.monitor_failed},
          {"failed_over", run.failed_over},
          {"startup_restarts", startup_restarts},
          {"children", cs}};
}

}  // namespace quad::launch
