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
//  "x": [...], "y": [...], "x_d": [...], "y_d": [...]} (columns, for charting)
nlohmann::json series_json(int id, const std::vector<SeriesPoint>& points);

}  // namespace quad
