// Real time: whether the loop keeps up with its period, seen from the plant. A command's
// delay is what the physics feels: from its measurement's time (step k at k control_dt) to
// the plant's tick it first acts at, on the plant's own simulated clock, so a plant that runs
// late itself counts as well as slow controllers. Its lateness is that delay less what the
// faults in force put on its way on purpose (fault rules on the inner loop's links, transport
// delay): an experiment's delay is the experiment, not the machine. A command later than the
// failsafe's timeout is not counted (the plant's choice): it comes from a link or a process
// that was silent (frozen, cut), which the failsafe handles vehicle by vehicle. Nor is a
// window in which fewer than a quarter of the commands due came: that loop is silent, not
// slow, the failsafe's case too; a loop that cannot keep up still delivers most of them
// (40 % and more, measured). The plant also leaves out a vehicle's commands after a silence
// longer than the failsafe's timeout until one is on time again (a restarted controller
// catching up, a cut link's backlog draining). Nor a command on its way while the machine
// stalled (the process's stall watch, quad/dds/stall_watch.h, saw the CPUs taken from every
// thread, its own at the highest priority: the hypervisor or the kernel, not the loop's pace):
// a 60 ms stall makes more than half of a 0.1 s window late on a machine that keeps up
// otherwise. A machine that stalls most of the time cannot keep real time either: when more
// than half of the commands of the last second were on their way in a stall, the loop is
// behind as well.
//
// The loop falls behind when, over the latest window of control periods, more than half of
// the commands came later than the bound (their median lateness passed it), with at least a
// window's worth of periods seen: a machine stall delays the few commands on its way, a
// machine that cannot keep up delays all of them. The bound defaults to three quarters of the
// inner loop's delay margin (inner_loop_delay_margin_s): beyond the margin the vehicles
// diverge, at the bound they still fly, so the failsafe takes them level rather than the
// ground. (Half the margin was too strict: 512 vehicles at 250 Hz on 2 cores fly converged
// with up to 51 % of a window's commands later than that, docs/operations.md.)
// Pure: std only.
#pragma once

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "quad/roles/samples.h"

namespace quad::roles {

// The delay [s] a command may have (measurement to its first effect) before the inner rate
// loop J w_dot = -K_xi w (eq. 18's damping term about the body axes) loses its stability:
// a first-order loop s + a e^(-s tau) is stable for a tau < pi / 2, and the command's hold
// over a control period adds half a period: pi / (2 max_i K_xi,ii / J_ii) - control_dt / 2,
// the smallest over `vehicles` (the fastest axis of the stiffest vehicle). Paper gains
// (K_xi 3, J_x 0.01 kg m^2: 300 rad/s): 5.24 ms - 1 ms = 4.24 ms at 500 Hz. 0 when no margin
// is left (a control period already too long for the gains).
double inner_loop_delay_margin_s(const std::vector<VehicleConfig>& vehicles, double control_dt);

class LoopKeeping {
 public:
  struct Params {
    double bound_s = 0.0;     // a command later than this is late [s], > 0
    long window_periods = 0;  // control periods the median is taken over, >= 1
    double control_dt = 0.0;  // [s], for the reason's times
    std::string bound_from;   // where the bound comes from, for the reason
  };
  // The scenario's bound (realtime.lateness_bound) or, when 0, three quarters of the margin; the
  // window: 0.1 s, at least 10 periods.
  static Params from(const RoleSetup& setup);

  explicit LoopKeeping(const Params& p) : p_(p) {}
  // A command of step k arrived; `lateness_s`: its delay less the injected one; `in_stall`:
  // the machine stalled on its way (then only counted against the stalls' share).
  void add(double lateness_s, bool in_stall = false);
  // Control period k ended, `due` commands were due in it (the vehicles flying). True once, at
  // the period the window first says the loop fell behind; reason() then says how far.
  bool end_period(long k, long due);
  bool behind() const { return behind_; }
  // The largest share of late commands in a whole window so far (how close the loop came to
  // the verdict: behind past 0.5).
  double worst_late_share() const { return worst_share_; }
  // Commands left out because the machine stalled on their way, so far.
  long commands_in_stalls() const { return stalled_total_; }
  // "from step 51 (0.102 s): 100 % of the 25 600 commands of the last 0.100 s acted 3.0 ms or
  // more after their measurement (the median), beyond the bound of 3.18 ms (three quarters of the
  // inner loop's delay margin)"; empty while the loop keeps up.
  const std::string& reason() const { return reason_; }
  const Params& params() const { return p_; }

 private:
  struct Period {
    long commands = 0, late = 0, due = 0, stalled = 0;
    std::vector<long> bins;  // commands by lateness, kBin wide (the last: all beyond)
  };
  static constexpr double kBin = 0.0005;  // [s]
  static constexpr int kBins = 256;
  static constexpr long kStallWindows = 10;  // the stalls' share is over 10 windows (1 s)
  bool stalled_most(long k);
  Params p_;
  Period now_;
  std::deque<Period> window_;
  std::deque<std::pair<long, long>> stall_span_;  // per period: commands (all), in a stall
  long span_commands_ = 0, span_stalled_ = 0, stalled_total_ = 0;
  bool behind_ = false;
  double worst_share_ = 0.0;
  std::string reason_;
};

}  // namespace quad::roles
