#include "quad/monitor/terminal_view.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace quad {
namespace {

const char* kRed = "\033[31m";
const char* kGreen = "\033[32m";
const char* kYellow = "\033[33m";
const char* kBold = "\033[1m";
const char* kReset = "\033[0m";

std::string fmt(const char* f, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The vehicles with a stale link.
std::set<int> stale_vehicles(const Snapshot& s) {
  std::set<int> out;
  for (const auto& l : s.links)
    if (l.stats.stale) out.insert(l.vehicle);
  return out;
}

}  // namespace

std::string render_table(const Snapshot& s, const TerminalViewOptions& o) {
  const auto paint = [&](const char* c, const std::string& text) {
    return o.colour ? std::string(c) + text + kReset : text;
  };
  std::string out;
  // 3 + 7 + 6 x 9 + 6 + 9 = 79 columns.
  out +=
      paint(kBold, "veh   t[s]  |dp|[m] rms|dp|  |p~|[m] |v~|m/s     |de|  T[N]  |tau|Nm state") +
      "\n";
  const std::set<int> stale = stale_vehicles(s);
  int shown = 0;
  for (const auto& v : s.vehicles) {
    if (shown++ >= o.max_vehicles) break;
    std::string state = "-";
    const char* c = kYellow;
    if (v.diverged) {
      state = "DIVERGED";
      c = kRed;
    } else if (v.failsafe != "off") {
      state = "FAILSAFE";
      c = kRed;
    } else if (stale.count(v.id)) {
      state = "STALE";
      c = kRed;
    } else if (v.step < 0) {
      state = "waiting";
    } else if (v.settled) {
      state = "settled";
      c = kGreen;
    } else {
      state = "moving";
    }
    char row[160];
    std::snprintf(row, sizeof row, "%3d %6.2f %s %s %s %s %s %5.2f %s ", v.id, v.t,
                  fmt("%8.1e", v.err_p.current).c_str(), fmt("%8.1e", v.err_p.rms).c_str(),
                  fmt("%8.1e", v.err_p_obs.current).c_str(),
                  fmt("%8.1e", v.err_v_obs.current).c_str(), fmt("%8.1e", v.dq_eps.current).c_str(),
                  v.thrust.current, fmt("%8.1e", v.tau_norm.current).c_str());
    out += row + paint(c, state) + "\n";
  }
  if (static_cast<int>(s.vehicles.size()) > o.max_vehicles)
    out += "... " + std::to_string(s.vehicles.size() - static_cast<std::size_t>(o.max_vehicles)) +
           " more vehicle(s)\n";
  const FleetStatus& f = s.fleet;
  char line[200];
  std::snprintf(line, sizeof line,
                "fleet: %d/%d settled, %d diverged | worst |dp| %.1e m, rms %.1e m", f.settled,
                f.vehicles, f.diverged, f.err_p.current, f.err_p.rms);
  const char* fc =
      f.diverged > 0 ? kRed : (f.settled == f.vehicles && f.vehicles > 0 ? kGreen : kYellow);
  out += paint(fc, line) + "\n";
  std::snprintf(line, sizeof line,
                "links: %zu, %d stale | lost %ld | deadline misses %ld | liveliness lost %ld",
                s.links.size(), f.stale_links, f.lost, f.deadline_missed, f.liveliness_lost);
  const bool bad = f.stale_links > 0 || f.deadline_missed > 0 || f.liveliness_lost > 0;
  out += (bad ? paint(kRed, line) : std::string(line)) + "\n";
  // Refused input samples (input_guard.h), only when there are any: a line of their own.
  if (f.rejected.total() > 0) {
    std::snprintf(line, sizeof line, "refused samples: %.70s", f.rejected.describe().c_str());
    out += paint(kRed, line) + "\n";
  }
  return out;
}

std::string render_log_line(const Snapshot& s) {
  double t = 0.0;
  for (const auto& v : s.vehicles) t = std::max(t, v.t);
  const FleetStatus& f = s.fleet;
  char line[320];
  std::snprintf(
      line, sizeof line,
      "t=%.2f s settled %d/%d diverged %d |dp| max %.2e m rms %.2e m |p~| max %.2e m "
      "|de| max %.2e | links %zu stale %d lost %ld deadline_missed %ld liveliness_lost %ld "
      "refused %ld",
      t, f.settled, f.vehicles, f.diverged, f.err_p.current, f.err_p.rms, f.err_p_obs.current,
      f.dq_eps.current, s.links.size(), f.stale_links, f.lost, f.deadline_missed, f.liveliness_lost,
      f.rejected.total());
  return line;
}

}  // namespace quad
