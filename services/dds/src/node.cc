#include "quad/dds/node.h"

#include <spdlog/spdlog.h>
#include <time.h>

#include <algorithm>

#include "quad/dds/fault_codec.h"
#include "quad/dds/stall_watch.h"

namespace quad::dds {

Node::Node(const NodeOptions& options)
    : options_(options),
      clock_(options.clock_offset),
      events_(options.events),
      // Fault rules name reading roles ("observer"): the name without its group ("-0").
      faults_(std::make_shared<FaultGate>(
          options.participant.name.substr(0, options.participant.name.find('-')),
          [this] { wakeup_.notify(); })),
      participant_(std::make_unique<Participant>(options.participant)) {
  if (options.clock_offset != 0.0)
    spdlog::warn(
        "clock: this process's send and receive stamps are {:+.3f} ms off the host's clock "
        "(--clock-offset: a host whose clock is off)",
        1e3 * options.clock_offset);
}

Node::~Node() {
  stop_link_reports();  // its thread writes with the participant's writer
  // The DDS entities go before the listeners and the fault gate they call.
  participant_.reset();
}

std::string Node::unmatched(const std::map<std::string, int>& expect) const {
  std::string missing;
  for (const auto& [topic, n] : expect) {
    bool found = false;
    for (const auto& l : listeners_) {
      if (l->topic() != topic) continue;
      found = true;
      const int m = l->status.matched;
      if (m < n)
        missing += (missing.empty() ? "" : ", ") + topic + " " + std::to_string(m) + "/" +
                   std::to_string(n);
    }
    if (!found) throw DdsError("--expect " + topic + ": this process has no endpoint on it");
  }
  return missing;
}

void Node::watch_stalls(double threshold_s, double note_s) {
  stall_watch_ = std::make_shared<StallWatch>(threshold_s, std::min(note_s, threshold_s), clock_);
}

bool Node::stalled_between(long long from_ns, long long to_ns) const {
  return stall_watch_ && stall_watch_->overlaps(from_ns, to_ns);
}

std::string Node::status_report() const {
  const nlohmann::json c = counters();
  const auto n = [&](const char* key) { return std::to_string(c[key].get<long>()); };
  return "deadline_missed=" + n("deadline_missed") + " liveliness_lost=" + n("liveliness_lost") +
         " incompatible_qos=" + n("incompatible_qos") + " samples_lost=" + n("samples_lost") +
         (c.contains("machine_stalls") ? " machine_stalls=" + n("machine_stalls") : std::string()) +
         " (outside the run: deadline_missed=" + n("deadline_missed_outside") + ")";
}

nlohmann::json Node::counters() const {
  long deadline = 0, outside = 0, lost = 0, incompatible = 0, samples_lost = 0;
  for (const auto& l : listeners_) {
    samples_lost += l->status.samples_lost;
    deadline += l->status.deadline_missed;
    outside += l->status.deadline_missed_outside;
    lost += l->status.liveliness_lost;
    incompatible += l->status.incompatible_qos;
  }
  nlohmann::json j = {{"deadline_missed", deadline},
                      {"deadline_missed_outside", outside},
                      {"liveliness_lost", lost},
                      {"incompatible_qos", incompatible},
                      {"samples_lost", samples_lost}};
  if (stall_watch_) {
    j["machine_stalls"] = stall_watch_->stalls();
    nlohmann::json at = nlohmann::json::array(), late = nlohmann::json::array();
    for (const StallWatch::Stall& s : stall_watch_->noted_stalls()) {
      at.push_back(s.at_ns);
      late.push_back(s.late_s * 1e3);
    }
    j["short_stalls"] = {{"min_late_ms", stall_watch_->note_s() * 1e3},
                         {"count", stall_watch_->noted()},
                         {"at_ns", at},
                         {"late_ms", late}};
  }
  nlohmann::json readers = nlohmann::json::array();
  for (const auto& l : listeners_) {
    if (!l->reads) continue;
    const long long lost_at = l->status.first_liveliness_lost_ns;
    readers.push_back(
        {{"topic", l->topic()},
         {"matched", l->status.matched.load()},
         {"deadline_missed", l->status.deadline_missed.load()},
         {"liveliness_lost", l->status.liveliness_lost.load()},
         {"first_liveliness_lost_ns", lost_at ? nlohmann::json(lost_at) : nlohmann::json()},
         {"liveliness_lost_ns", l->status.liveliness_lost_at.times()},
         {"deadline_missed_ns", l->status.deadline_missed_at.times()}});
  }
  j["readers"] = readers;
  const ParticipantOptions& p = options_.participant;
  j["udp_only"] = p.udp_only || p.transport_loss >= 0.0 || p.transport_delay > 0.0;
  j["security_role"] = p.security_dir.empty() ? nlohmann::json() : nlohmann::json(p.security_role);
  j["set_part_vehicles"] = options_.set_part_vehicles;
  j["run_id"] = p.run_id;
  j["localhost_only"] = p.localhost_only;
  j["other_runs"] = participant_->other_runs();
  j["other_run_participants"] = participant_->other_run_participants();
  if (faults_reader_) {  // this process follows the fault table (it reads loop samples)
    const FaultGate::Table t = faults_->table();
    nlohmann::json rules = nlohmann::json::array();
    for (const FaultRule& r : t.rules) rules.push_back(describe(r));
    j["faults"] = {{"version", t.version},
                   {"seed", t.seed},
                   {"rules", rules},
                   {"dropped", faults_->dropped()},
                   {"delayed", faults_->delayed()}};
  }
  if (const auto t = participant_->transport_counts())
    j["transport"] = {{"received", t->received}, {"dropped", t->dropped}, {"delayed", t->delayed}};
  return j;
}

}  // namespace quad::dds
