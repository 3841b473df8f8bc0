#include "quad/monitor/host_links.h"

#include <algorithm>
#include <cmath>

namespace quad {

std::string writer_role(const std::string& topic) {
  if (topic == "measurement") return "plant";
  if (topic == "estimate") return "observer";
  if (topic == "attitude_setpoint") return "position";
  if (topic == "actuator") return "attitude";
  return "";
}

HostLinks host_links(const std::vector<LinkSample>& links,
                     const std::map<std::pair<std::string, int>, std::string>& host_of) {
  std::map<std::pair<std::string, std::string>, std::vector<double>> by_pair;
  for (const auto& l : links) {
    if (l.samples <= 0) continue;
    const auto w = host_of.find({writer_role(l.topic), l.vehicle});
    const auto r = host_of.find({l.reader.substr(0, l.reader.find('-')), l.vehicle});
    if (w == host_of.end() || r == host_of.end()) continue;
    by_pair[{w->second, r->second}].push_back(l.latency_p50_us);
  }
  HostLinks out;
  std::map<std::pair<std::string, std::string>, double> median;
  for (auto& [key, v] : by_pair) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double m = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    median[key] = m;
    out.latencies.push_back({key.first, key.second, static_cast<int>(n), m});
  }
  for (const auto& [key, ab] : median) {
    const auto& [a, b] = key;
    if (a == b) continue;
    const auto back = median.find({b, a});
    if (back != median.end() && b < a) continue;  // listed once, as (min, max)
    HostPair p;
    const bool forward = a < b;
    p.a = forward ? a : b;
    p.b = forward ? b : a;
    if (back == median.end()) {
      (forward ? p.a_to_b_us : p.b_to_a_us) = ab;
      p.clock_suspect = ab < 0;
    } else {
      p.a_to_b_us = ab;
      p.b_to_a_us = back->second;
      p.both_ways = true;
      p.round_trip_us = p.a_to_b_us + p.b_to_a_us;
      p.offset_us = 0.5 * (p.a_to_b_us - p.b_to_a_us);
      p.clock_suspect =
          p.a_to_b_us < 0 || p.b_to_a_us < 0 || std::abs(p.offset_us) > p.round_trip_us / 3.0;
    }
    out.pairs.push_back(p);
  }
  return out;
}

}  // namespace quad
