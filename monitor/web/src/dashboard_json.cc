#include "quad/monitor/dashboard_json.h"

#include "json_number.h"

namespace quad {
namespace {

using web_detail::num;

// {"total": n, "non-finite": n, "quaternion norm": n, ...}
nlohmann::json rejected_json(const RejectCounts& r) {
  nlohmann::json j = {{"total", r.total()}};
  for (int k = 0; k < kRejectionKinds; ++k) j[to_string(static_cast<Rejection>(k))] = r.by_kind[k];
  return j;
}

nlohmann::json signal(const SignalStatus& s) {
  return {{"current", num(s.current)}, {"rms", num(s.rms)}, {"max", num(s.max)}};
}

}  // namespace

nlohmann::json fleet_json(const Snapshot& s) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (const auto& v : s.vehicles)
    vehicles.push_back(
        {{"id", v.id},
         {"step", v.step},
         {"t", num(v.t)},
         {"err_p", signal(v.err_p)},
         {"err_p_obs", signal(v.err_p_obs)},
         {"err_v_obs", signal(v.err_v_obs)},
         {"dq_eta", signal(v.dq_eta)},
         {"dq_eps", signal(v.dq_eps)},
         {"thrust", signal(v.thrust)},
         {"tau_norm", signal(v.tau_norm)},
         {"theta_hat", {num(v.theta_hat[0]), num(v.theta_hat[1]), num(v.theta_hat[2])}},
         {"settled", v.settled},
         {"diverged", v.diverged},
         {"failsafe", v.failsafe},
         {"failsafe_entries", v.failsafe_entries}});
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : s.links)
    links.push_back({{"topic", l.topic},
                     {"reader", l.reader},
                     {"vehicle", l.vehicle},
                     {"samples", l.stats.samples},
                     {"rate_hz", num(l.stats.rate_hz)},
                     {"age_s", num(l.stats.age_s)},
                     {"latency_p50_us", num(l.stats.latency_p50_us)},
                     {"latency_p99_us", num(l.stats.latency_p99_us)},
                     {"lost", l.stats.lost},
                     {"out_of_order", l.stats.out_of_order},
                     {"deadline_missed", l.stats.deadline_missed},
                     {"liveliness_lost", l.stats.liveliness_lost},
                     {"writer_changes", l.stats.writer_changes},
                     {"gap_max_s", num(l.stats.gap_max_s)},
                     {"rejected", rejected_json(l.stats.rejected)},
                     {"stale", l.stats.stale}});
  // Between hosts (a deployment's run): latency per direction, and per pair the clock check.
  nlohmann::json latencies = nlohmann::json::array(), pairs = nlohmann::json::array();
  for (const auto& h : s.hosts.latencies)
    latencies.push_back({{"from", h.from},
                         {"to", h.to},
                         {"links", h.links},
                         {"latency_p50_us", num(h.latency_p50_us)}});
  for (const auto& p : s.hosts.pairs)
    pairs.push_back({{"a", p.a},
                     {"b", p.b},
                     {"a_to_b_us", num(p.a_to_b_us)},
                     {"b_to_a_us", num(p.b_to_a_us)},
                     {"both_ways", p.both_ways},
                     {"round_trip_us", p.both_ways ? num(p.round_trip_us) : nlohmann::json()},
                     {"clock_offset_us", p.both_ways ? num(p.offset_us) : nlohmann::json()},
                     {"clock_suspect", p.clock_suspect}});
  const FleetStatus& f = s.fleet;
  return {{"finished", s.finished},
          {"hosts", {{"latencies", latencies}, {"pairs", pairs}}},
          {"fleet",
           {{"vehicles", f.vehicles},
            {"failsafe", f.failsafe},
            {"settled", f.settled},
            {"diverged", f.diverged},
            {"err_p", signal(f.err_p)},
            {"err_p_obs", signal(f.err_p_obs)},
            {"err_v_obs", signal(f.err_v_obs)},
            {"dq_eps", signal(f.dq_eps)},
            {"lost", f.lost},
            {"deadline_missed", f.deadline_missed},
            {"liveliness_lost", f.liveliness_lost},
            {"stale_links", f.stale_links},
            {"rejected", rejected_json(f.rejected)}}},
          {"vehicles", vehicles},
          {"links", links}};
}

nlohmann::json series_json(int id, const std::vector<SeriesPoint>& points) {
  static const std::pair<const char*, double SeriesPoint::*> columns[] = {
      {"t", &SeriesPoint::t},
      {"err_p", &SeriesPoint::err_p},
      {"err_p_obs", &SeriesPoint::err_p_obs},
      {"err_v_obs", &SeriesPoint::err_v_obs},
      {"dq_eps", &SeriesPoint::dq_eps},
      {"dq_eta", &SeriesPoint::dq_eta},
      {"x", &SeriesPoint::x},
      {"y", &SeriesPoint::y},
      {"z", &SeriesPoint::z},
      {"x_d", &SeriesPoint::x_d},
      {"y_d", &SeriesPoint::y_d},
      {"z_d", &SeriesPoint::z_d},
      {"theta_1", &SeriesPoint::theta_1},
      {"theta_2", &SeriesPoint::theta_2},
      {"theta_3", &SeriesPoint::theta_3},
      {"thrust", &SeriesPoint::thrust},
      {"tau_norm", &SeriesPoint::tau_norm}};
  nlohmann::json j = {{"id", id}};
  for (const auto& [name, member] : columns) {
    nlohmann::json& c = j[name] = nlohmann::json::array();
    for (const SeriesPoint& p : points) c.push_back(num(p.*member));
  }
  return j;
}

}  // namespace quad
