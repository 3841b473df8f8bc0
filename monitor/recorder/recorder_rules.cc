#include "recorder_rules.h"

#include "quad/monitor/mcap_recording.h"

namespace quad {

std::uint64_t McapTimes::log_time(double t_s, long long wall_ns) const {
  if (lockstep) return dds::mcap_time(t_s);
  return wall_ns > 0 ? static_cast<std::uint64_t>(wall_ns) : 0;
}

std::uint64_t McapTimes::publish_time(long long sent_ns, std::uint64_t log_time) {
  return sent_ns > 0 ? static_cast<std::uint64_t>(sent_ns) : log_time;
}

bool McapTimes::records(unsigned long long step) const {
  return decimate <= 1 || step % static_cast<unsigned long long>(decimate) == 0;
}

void SilenceWatch::on_truth(long long now_ns) {
  if (first_truth_s_ < 0.0) first_truth_s_ = 1e-9 * static_cast<double>(now_ns - listen_ns_);
}

std::optional<SilenceWatch::Silence> SilenceWatch::check(long long now_ns, int matched) {
  if (first_truth_s_ >= 0.0) return std::nullopt;
  const double waited = 1e-9 * static_cast<double>(now_ns - listen_ns_);
  if (gate_.check("truth", waited) != roles::StartupGate::Verdict::Note) return std::nullopt;
  ++notes_;
  return Silence{waited, matched};
}

std::string SilenceWatch::Silence::message(const Context& where) const {
  std::string m = "nothing recorded after " + std::to_string(static_cast<long>(waited_s + 0.5)) +
                  " s: no sample on " + where.topic + " yet; ";
  if (matched == 0)
    m += "no writer of it matched: is a run flying on domain " + std::to_string(where.domain) +
         " with run id '" + where.run_id + "'?";
  else
    m += std::to_string(matched) + " writer(s) matched, but none of their samples came";
  if (where.udp_off_loopback)
    m += " A run on this host is reached on UDP at 127.0.0.1 only: start this process with "
         "--localhost-only too.";
  return m;
}

bool csv_at_end(const std::string& mode, std::size_t vehicles, bool mcap) {
  if (!mcap) return false;
  return mode == "end" || (mode == "auto" && vehicles > kCsvLiveMaxVehicles);
}

}  // namespace quad
