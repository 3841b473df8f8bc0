// The start-up handshake. Every process creates its endpoints and waits until each has the
// matches the launcher expects of it (--expect TOPIC=N); then every process but the plant
// says so on process_ready. The plant, which starts the loop, waits for its own matches and
// for the ready of every process the launcher counts (--expect-ready N).
//
// So step 0 goes out once every reader and writer of the run has matched, both ways. Without
// it a sample written while its reader was known to the writer but not yet the writer to the
// reader was dropped and waited for a reliability repair: lock-step runs stalled at start for
// tens of ms, and up to a heartbeat period when the first handshake was lost.
//
// Fan-out order. A Fast DDS writer sends a sample to its readers one after the other, in the
// order they matched, and each send wakes a process: on two cores the second reader also
// waits for a free core. So a reader off the critical path is created once the critical
// reader of the same writer has matched (observer: its actuator reader, after the plants are
// up; attitude controller: its measurement reader, after its actuator writer matched). What
// it gains: docs/performance.md.
#pragma once

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <initializer_list>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "QuadPubSubTypes.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"
#include "quad/roles/startup_gate.h"
#include "quad/runtime/service.h"
#include "quad/runtime/status.h"

namespace quad::dds {

class Startup {
 public:
  enum class Role { Announces, Waits };  // services and monitors announce; plants wait
  // `role_name`: plant, observer, ...; the process is named on process_ready by it, the host
  // and the pid (unique on a domain). `status`: the process's status file (status.h), written
  // when its start-up ends without completing (timed out, or stopped):
  // {"role", "finished": false, "startup_complete": false, "startup_waiting_for",
  // "startup_missing"}.
  Startup(Node& node, Role role, const std::string& role_name, std::filesystem::path status = {})
      : node_(node), role_(role_name), name_(process_name(role_name)), status_(std::move(status)) {
    const std::string p = profile(Mode::Lockstep, "config", role == Role::Announces);
    if (role == Role::Announces)
      writer_ = node.writer<quad_msgs::ProcessReady, quad_msgs::ProcessReadyPubSubType>(
          topics::kProcessReady, p);
    else
      reader_ = node.reader<quad_msgs::ProcessReady, quad_msgs::ProcessReadyPubSubType>(
          topics::kProcessReady, p);
  }

  // Waits until every --expect is met; throws std::runtime_error naming what is missing after
  // the match timeout (StartupIncomplete); returns false when a stop was requested.
  bool wait_matched(const ServiceSetup& S) {
    return wait(
        S, [&] { return node_.unmatched(S.expect); }, "matches");
  }
  // The same for some topics only (those of S.expect among `topics`).
  bool wait_matched(const ServiceSetup& S, std::initializer_list<const char*> topics) {
    std::map<std::string, int> some;
    for (const char* t : topics)
      if (S.expect.count(t)) some[t] = S.expect.at(t);
    return wait(
        S, [&] { return node_.unmatched(some); }, "matches");
  }

  // Waits until `missing()` returns "" (it says what is still missing); like wait_matched.
  template <typename F>
  bool wait_for(const char* what, const ServiceSetup& S, F&& missing) {
    return wait(S, std::forward<F>(missing), what);
  }

  // Announces this process ready (Role::Announces).
  void announce() {
    quad_msgs::ProcessReady r;
    r.name(name_);
    r.send_time_ns(node_.clock().now_ns());
    if (!writer_.raw()->write(&r))
      throw DdsError("cannot write on '" + std::string(topics::kProcessReady) + "'");
  }

  // Waits until `n` distinct processes have announced (Role::Waits); like wait_matched.
  bool wait_ready(int n, const ServiceSetup& S) {
    return wait(
        S,
        [&]() -> std::string {
          reader_.take_each(
              [&](const quad_msgs::ProcessReady& r) { ready_.insert(r.name().to_string()); });
          if (static_cast<int>(ready_.size()) >= n) return "";
          return std::to_string(ready_.size()) + "/" + std::to_string(n) + " processes ready";
        },
        "ready processes");
  }

 private:
  static std::string process_name(const std::string& role) {
    char host[32] = {};
    ::gethostname(host, sizeof host - 1);
    return (role + "@" + host).substr(0, 48) + ":" + std::to_string(::getpid());
  }

  template <typename F>
  bool wait(const ServiceSetup& S, F&& missing, const char* what) {
    const auto t0 = std::chrono::steady_clock::now();
    roles::StartupGate gate(S.match_timeout);
    while (true) {
      const std::string m = missing();
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (stop_requested()) {
        if (!m.empty()) spdlog::info("stopped during start-up; still waiting for {}: {}", what, m);
        incomplete(what, m);
        return false;
      }
      switch (gate.check(m, waited)) {
        case roles::StartupGate::Verdict::Open:
          spdlog::debug("{} complete after {:.3f} s", what, waited);
          return true;
        case roles::StartupGate::Verdict::GiveUp:
          incomplete(what, m);
          throw StartupIncomplete("start-up: not all " + std::string(what) + " after " +
                                  std::to_string(S.match_timeout) + " s (--match-timeout): " + m);
        case roles::StartupGate::Verdict::Note:
          spdlog::info("start-up: still waiting for {} after {:.0f} s: {}", what, waited, m);
          break;
        case roles::StartupGate::Verdict::Wait:
          break;
      }
      node_.wakeup().wait_for(std::chrono::milliseconds(10));
    }
  }

  void incomplete(const char* what, const std::string& missing) const {
    nlohmann::json st = status_of(node_, role_.substr(0, role_.find('-')), role_, false);
    st["startup_complete"] = false;
    st["startup_waiting_for"] = what;
    st["startup_missing"] = missing;
    write_status(status_, st);
  }

  Node& node_;
  std::string role_;
  std::string name_;
  std::filesystem::path status_;
  Writer<quad_msgs::ProcessReady> writer_;
  Reader<quad_msgs::ProcessReady> reader_;
  std::set<std::string> ready_;
};

}  // namespace quad::dds
