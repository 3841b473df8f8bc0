#include "quad/roles/loop_keeping.h"

#include <algorithm>
#include <cmath>

#include "text.h"

namespace quad::roles {

double inner_loop_delay_margin_s(const std::vector<VehicleConfig>& vehicles, double control_dt) {
  double fastest = 0.0;  // [rad/s]
  for (const VehicleConfig& v : vehicles)
    for (int i = 0; i < 3; ++i)
      fastest = std::max(fastest, v.attitude.K_xi(i, i) / v.plant.inertia(i));
  if (fastest <= 0.0) return 0.0;
  return std::max(0.0, M_PI / (2.0 * fastest) - control_dt / 2.0);
}

LoopKeeping::Params LoopKeeping::from(const RoleSetup& setup) {
  Params p;
  p.control_dt = setup.control_dt;
  p.window_periods = std::max(10L, std::lround(0.1 / setup.control_dt));
  if (setup.realtime.lateness_bound_s > 0.0) {
    p.bound_s = setup.realtime.lateness_bound_s;
    p.bound_from = "realtime.lateness_bound";
  } else {
    const double margin = inner_loop_delay_margin_s(setup.vehicles, setup.control_dt);
    // No margin left: any delay is too much; the smallest bin still lets a command in time
    // through (a period already too long for the gains is the scenario's, not the machine's).
    p.bound_s = std::max(0.75 * margin, kBin);
    p.bound_from =
        "three quarters of the inner loop's delay margin of " + fixed(margin * 1e3, 2) + " ms";
  }
  return p;
}

void LoopKeeping::add(double lateness_s, bool in_stall) {
  if (in_stall) {
    ++now_.stalled;
    ++stalled_total_;
    return;
  }
  if (now_.bins.empty()) now_.bins.assign(kBins, 0);
  ++now_.commands;
  if (lateness_s > p_.bound_s) ++now_.late;
  const long bin = std::lround(std::floor(std::max(0.0, lateness_s) / kBin));
  ++now_.bins[static_cast<std::size_t>(std::min<long>(bin, kBins - 1))];
}

// More than half of the commands of the last kStallWindows windows came through a stall, with
// at least that much seen.
bool LoopKeeping::stalled_most(long k) {
  const long span = kStallWindows * p_.window_periods;
  if (static_cast<long>(stall_span_.size()) < span || 2 * span_stalled_ <= span_commands_)
    return false;
  behind_ = true;
  reason_ =
      "from step " + std::to_string(k) + " (" + fixed(static_cast<double>(k) * p_.control_dt, 3) +
      " s): " +
      fixed(100.0 * static_cast<double>(span_stalled_) / static_cast<double>(span_commands_), 0) +
      " % of the " + std::to_string(span_commands_) + " commands of the last " +
      fixed(static_cast<double>(span) * p_.control_dt, 3) +
      " s were on their way while the machine stalled (every CPU taken from the processes, "
      "their stall watch's threads at the highest priority included)";
  return true;
}

bool LoopKeeping::end_period(long k, long due) {
  now_.due = due;
  stall_span_.emplace_back(now_.commands + now_.stalled, now_.stalled);
  span_commands_ += now_.commands + now_.stalled;
  span_stalled_ += now_.stalled;
  if (static_cast<long>(stall_span_.size()) > kStallWindows * p_.window_periods) {
    span_commands_ -= stall_span_.front().first;
    span_stalled_ -= stall_span_.front().second;
    stall_span_.pop_front();
  }
  window_.push_back(std::move(now_));
  now_ = Period{};
  if (static_cast<long>(window_.size()) > p_.window_periods) window_.pop_front();
  if (behind_ || static_cast<long>(window_.size()) < p_.window_periods) return false;
  if (stalled_most(k)) return true;
  long commands = 0, late = 0, due_in_window = 0;
  for (const Period& q : window_) {
    commands += q.commands;
    late += q.late;
    due_in_window += q.due;
  }
  // Silent, or stalled, not slow: too few commands counted to judge the pace by.
  if (commands == 0 || 4 * commands < due_in_window) return false;
  const double share = static_cast<double>(late) / static_cast<double>(commands);
  worst_share_ = std::max(worst_share_, share);
  if (2 * late <= commands) return false;
  // The median's bin, for the reason.
  std::vector<long> bins(kBins, 0);
  for (const Period& q : window_)
    for (std::size_t i = 0; i < q.bins.size(); ++i) bins[i] += q.bins[i];
  long seen = 0;
  int median = 0;
  while (median < kBins - 1 && (seen += bins[static_cast<std::size_t>(median)]) * 2 < commands)
    ++median;
  behind_ = true;
  const double t = static_cast<double>(k) * p_.control_dt;
  const double span = static_cast<double>(p_.window_periods) * p_.control_dt;
  reason_ = "from step " + std::to_string(k) + " (" + fixed(t, 3) +
            " s): " + fixed(100.0 * share, 0) + " % of the " + std::to_string(commands) +
            " commands of the last " + fixed(span, 3) + " s came more than " +
            fixed(p_.bound_s * 1e3, 2) + " ms after their measurement, the median " +
            (median == kBins - 1
                 ? "beyond " + fixed(median * kBin * 1e3, 1)
                 : fixed(median * kBin * 1e3, 1) + " to " + fixed((median + 1) * kBin * 1e3, 1)) +
            " ms (faults injected on purpose excluded); the bound: " + p_.bound_from;
  return true;
}

}  // namespace quad::roles
