// A number for the dashboard's JSON: JSON has no NaN or infinity, so a non-finite number goes
// out as null (dashboard_json.cc, timeline_json.cc).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace quad::web_detail {

inline nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace quad::web_detail
