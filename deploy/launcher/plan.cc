#include "plan.h"

#include <unistd.h>

#include <algorithm>

namespace quad::launch {
namespace {

std::string join_ids(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) s += (s.empty() ? "" : ",") + std::to_string(id);
  return s;
}

struct Process {
  Role role;
  std::string suffix, host;  // name: role-suffix (the recorder: "recorder")
  std::vector<int> vehicles;
  int group = 0;
};

}  // namespace

std::vector<PlannedChild> plan_run(const PlanOptions& o, const std::vector<int>& ids) {
  // Where each process runs, and for which vehicles.
  std::vector<Process> procs;
  bool have_recorder = false;
  if (o.deployment) {
    const Deployment& d = *o.deployment;
    int g = 0;
    for (const auto& h : d.hosts) {
      const auto vs = vehicle_ids(h.vehicles, ids, d.file.string() + ": " + h.name);
      for (Role r : h.roles) {
        if (r == Role::Recorder) {
          have_recorder = !o.no_recorder;
          if (have_recorder) procs.push_back({r, "", h.name, ids, 0});
        } else {
          procs.push_back({r, h.name, h.name, vs, g});
        }
      }
      ++g;
    }
  } else {
    const std::size_t n = o.per_process > 0 ? o.per_process : ids.size();
    have_recorder = !o.no_recorder;
    if (have_recorder) procs.push_back({Role::Recorder, "", "", ids, 0});
    int g = 0;
    for (std::size_t i = 0; i < ids.size(); i += n, ++g) {
      const std::vector<int> vs(ids.begin() + static_cast<long>(i),
                                ids.begin() + static_cast<long>(std::min(ids.size(), i + n)));
      for (Role r : kLoopRoles) procs.push_back({r, std::to_string(g), "", vs, g});
    }
  }
  // Start order: recorder, services, plants (the plants start step 0 once all are ready).
  std::stable_sort(procs.begin(), procs.end(), [](const Process& a, const Process& b) {
    const auto rank = [](Role r) { return r == Role::Recorder ? 0 : r == Role::Plant ? 2 : 1; };
    return rank(a.role) < rank(b.role);
  });

  // What each process waits for: every endpoint matched with every process of the run that
  // starts on time (a role started late is not waited for: it catches up from the durable
  // history).
  std::map<Role, int> count;
  for (const auto& p : procs) ++count[p.role];
  const auto on = [&](Role role) { return o.start_delay.count(role) ? 0 : count[role]; };
  const int rec = have_recorder && !o.start_delay.count(Role::Recorder) ? 1 : 0;
  const auto e = [](const std::string& topic, int n) {
    return "--expect=" + topic + "=" + std::to_string(n);
  };
  // The recorder reads the loop topics' batched feeds (record_feed.h), never the loop topics.
  const int ready =
      on(Role::Observer) + on(Role::Position) + on(Role::Attitude) * (o.standby ? 2 : 1) + rec;
  std::map<Role, std::vector<std::string>> expect = {
      {Role::Recorder,
       {e("record_truth", on(Role::Plant)), e("record_measurement", on(Role::Plant)),
        e("record_estimate", on(Role::Observer)), e("record_attitude_setpoint", on(Role::Position)),
        e("record_actuator", on(Role::Attitude))}},
      {Role::Observer,
       {e("measurement", on(Role::Plant)), e("actuator", on(Role::Attitude)),
        e("estimate", on(Role::Position)), e("record_estimate", rec)}},
      {Role::Position,
       {e("estimate", on(Role::Observer)), e("mission", 1),
        e("attitude_setpoint", on(Role::Attitude)), e("record_attitude_setpoint", rec)}},
      {Role::Attitude,
       {e("measurement", on(Role::Plant)), e("attitude_setpoint", on(Role::Position)),
        e("actuator", on(Role::Plant) + on(Role::Observer)), e("record_actuator", rec)}},
      {Role::Plant,
       {e("measurement", on(Role::Observer) + on(Role::Attitude)),
        e("actuator", on(Role::Attitude)), e("record_truth", rec), e("record_measurement", rec),
        "--expect-ready", std::to_string(ready)}}};
  // Without a recorder the roles write no recording feeds (--no-record-feeds), so they have
  // no endpoint to expect matches on there.
  if (!have_recorder)
    for (auto& [role, args] : expect)
      args.erase(
          std::remove_if(args.begin(), args.end(),
                         [](const std::string& a) { return a.rfind("--expect=record_", 0) == 0; }),
          args.end());
  if (o.deployment)
    expect[Role::Recorder].insert(expect[Role::Recorder].end(),
                                  {"--deploy", o.deployment->file.string()});
  expect[Role::Recorder].insert(
      expect[Role::Recorder].begin(),
      {"--out", o.out_dir.string(), "--decimate", std::to_string(o.decimate), "--mcap-compression",
       o.mcap_compression, "--csv", o.csv, "--view", o.recorder_view, "--view-fd", o.view_fd,
       "--http", std::to_string(o.http_port), "--http-bind", o.http_bind});
  if (o.no_mcap) expect[Role::Recorder].push_back("--no-mcap");
  if (!o.no_mcap)
    expect[Role::Recorder].insert(expect[Role::Recorder].end(),
                                  {"--scene-hz", std::to_string(o.scene_hz)});
  if (o.foxglove_port > 0)
    expect[Role::Recorder].insert(
        expect[Role::Recorder].end(),
        {"--foxglove", std::to_string(o.foxglove_port), "--foxglove-bind", o.foxglove_bind});
  for (const std::string& h : o.http_hosts)
    expect[Role::Recorder].insert(expect[Role::Recorder].end(), {"--http-host", h});
  if (!o.http_token_file.empty())
    expect[Role::Recorder].insert(expect[Role::Recorder].end(),
                                  {"--http-token-file", o.http_token_file.string()});

  std::vector<PlannedChild> out;
  const auto add = [&](const Process& p, const std::string& name, std::vector<std::string> extra) {
    Child c;
    c.role = p.role;
    c.name = name;
    const int prio =
        p.role == Role::Recorder || o.rt_priority == 0
            ? 0
            : (p.role == Role::Plant ? std::min(99, o.rt_priority + 10) : o.rt_priority);
    c.argv = {(o.bin_dir / ("quad_" + std::string(to_string(p.role)))).string(),
              "--scenario",
              o.scenario.string(),
              "--vehicles",
              join_ids(p.vehicles),
              "--name",
              c.name,
              "--domain",
              std::to_string(o.domain),
              "--mode",
              o.mode,
              "--qos",
              o.qos.string(),
              "--log-level",
              o.log_level,
              "--rt-priority",
              std::to_string(prio)};
    if (o.transport_loss >= 0.0) {
      c.argv.push_back("--transport-loss");
      c.argv.push_back(std::to_string(o.transport_loss));
    }
    if (o.transport_delay > 0.0) {
      c.argv.push_back("--transport-delay");
      c.argv.push_back(std::to_string(o.transport_delay));
    }
    if (o.udp_only) c.argv.push_back("--udp-only");
    if (!have_recorder && p.role != Role::Recorder) c.argv.push_back("--no-record-feeds");
    c.argv.insert(c.argv.end(), extra.begin(), extra.end());
    c.log = o.out_dir / "logs" / (c.name + ".log");
    c.argv.insert(c.argv.end(),
                  {"--status", (o.out_dir / "logs" / (c.name + ".status.json")).string()});
    if (p.role == Role::Recorder && o.recorder_view == "table") c.fd3 = STDOUT_FILENO;
    c.start_delay_s = o.start_delay.count(p.role) ? o.start_delay.at(p.role) : 0.0;
    out.push_back({c, p.host, p.group});
  };
  for (const auto& p : procs) {
    const std::string role = to_string(p.role);
    const std::string name = p.suffix.empty() ? role : role + "-" + p.suffix;
    std::vector<std::string> extra = expect.at(p.role);
    // With a standby, both attitude controllers on UDP only: a primary SIGKILLed while it
    // held the lock of the plant's shared-memory port froze the standby's writes for ~1 s.
    if (p.role == Role::Attitude && o.standby && !o.udp_only) extra.push_back("--udp-only");
    // With --respawn, the processes it restarts on UDP only too. A process SIGKILLed while it
    // held shared-memory ports leaves them behind; its successor took the same port numbers
    // (the lowest free UDP ports), reset them as dead, and the other processes, still writing
    // into the old ports, never reached it: in the chaos soak a restarted observer or position
    // controller was never matched again.
    else if (o.respawn && !o.udp_only && is_controller(p.role))
      extra.push_back("--udp-only");
    add(p, name, extra);
    if (p.role == Role::Attitude && o.standby) {
      extra.push_back("--standby");
      add(p, "attitude-standby-" + p.suffix, extra);
    }
  }
  return out;
}

}  // namespace quad::launch
