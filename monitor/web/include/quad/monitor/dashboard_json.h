// The web dashboard's JSON: the fleet summary (GET /api/fleet, and every server-sent event)
// and a vehicle's chart series (GET /api/vehicles/<id>/series?since=T).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "quad/monitor/fleet_monitor.h"

namespace quad {

// {"finished", "fleet": {...}, "vehicles": [{id, step, t, err_p: {current, rms, max}, ...,
//  settled, diverged}], "links": [{topic, vehicle, rate_hz, age_s, latency_p50_us, ...}]}
nlohmann::json fleet_json(const Snapshot& s);

// {"id", "t": [...], "err_p": [...], "err_p_obs": [...], "err_v_obs": [...], "dq_eps": [...],
//  "dq_eta", "x", "y", "z", "x_d", "y_d", "z_d", "theta_1", "theta_2", "theta_3", "thrust",
//  "tau_norm"} (columns, for charting)
nlohmann::json series_json(int id, const std::vector<SeriesPoint>& points);

// The timeline's JSON (timeline_json.cc), in columns:
// {"links": [{"topic", "reader", "vehicle" (-1: the fleet's worst of a role), "t": [...],
//   "p50_us", "p99_us", "loss", "deadline_missed", "liveliness_lost"}]}, each series reduced to
// `buckets` points (0: all; timeline.h, downsample)
nlohmann::json link_series_json(const std::vector<LinkSeries>& links, std::size_t buckets);
// {"marks": [{"t", "kind", "topic", "text"}]}
nlohmann::json marks_json(const std::vector<Mark>& marks);
// {"t": [...], "err_p_max", "err_p_median", "err_p_obs_max", "err_p_obs_median", "vehicles"}
nlohmann::json fleet_series_json(const std::vector<FleetPoint>& points);

}  // namespace quad
