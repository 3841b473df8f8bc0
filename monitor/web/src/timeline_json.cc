// The timeline's JSON for the dashboard's charts (dashboard_json.h).
#include "json_number.h"
#include "quad/monitor/dashboard_json.h"

namespace quad {

using web_detail::num;

nlohmann::json link_series_json(const std::vector<LinkSeries>& links, std::size_t buckets) {
  nlohmann::json out = nlohmann::json::array();
  for (const LinkSeries& l : links) {
    const std::vector<LinkPoint> points = downsample(l.points, buckets);
    nlohmann::json t = nlohmann::json::array(), p50 = t, p99 = t, loss = t, dl = t, live = t;
    for (const LinkPoint& p : points) {
      t.push_back(num(p.t));
      p50.push_back(num(p.p50_us));
      p99.push_back(num(p.p99_us));
      loss.push_back(num(p.loss));
      dl.push_back(p.deadline_missed);
      live.push_back(p.liveliness_lost);
    }
    out.push_back({{"topic", l.topic},
                   {"reader", l.reader},
                   {"vehicle", l.vehicle},
                   {"t", t},
                   {"p50_us", p50},
                   {"p99_us", p99},
                   {"loss", loss},
                   {"deadline_missed", dl},
                   {"liveliness_lost", live}});
  }
  return {{"links", out}};
}

nlohmann::json marks_json(const std::vector<Mark>& marks) {
  nlohmann::json out = nlohmann::json::array();
  for (const Mark& m : marks)
    out.push_back({{"t", num(m.t)}, {"kind", m.kind}, {"topic", m.topic}, {"text", m.text}});
  return {{"marks", out}};
}

nlohmann::json fleet_series_json(const std::vector<FleetPoint>& points) {
  nlohmann::json t = nlohmann::json::array(), pm = t, pmed = t, om = t, omed = t, n = t;
  for (const FleetPoint& p : points) {
    t.push_back(num(p.t));
    pm.push_back(num(p.err_p_max));
    pmed.push_back(num(p.err_p_median));
    om.push_back(num(p.err_p_obs_max));
    omed.push_back(num(p.err_p_obs_median));
    n.push_back(p.vehicles);
  }
  return {{"t", t},
          {"err_p_max", pm},
          {"err_p_median", pmed},
          {"err_p_obs_max", om},
          {"err_p_obs_median", omed},
          {"vehicles", n}};
}

}  // namespace quad
