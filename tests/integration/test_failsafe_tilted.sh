#!/usr/bin/env bash
# The plant's failsafe through the rotors in a real-time flight: a vehicle on rotors.yaml's
# motors starts 170 deg from level, 60 m up, and its attitude controller is frozen (SIGSTOP)
# as soon as the loop has closed, so that no fresh command comes again. The failsafe takes it
# 0.25 s later, still far past the horizon, levels it through the rotors' allocation (below the
# horizon it asks no thrust and a levelling torque wider than the rotors' range: the allocator
# must give the largest part of it that fits) and descends. The plant's status says where the
# vehicle was and is: its tilt when the failsafe took it, its tilt, rate and vertical speed at
# the end, not crashed, and how far it fell.
source "$(dirname "$0")/../lib.sh" "$@"
cat > "$work/tilted.yaml" <<'YAML'
name: tilted
dt: 0.002
duration: 8.0
realtime:
  physics_dt: 0.001
  control_dt: 0.002
  deadline_periods: 8
  failsafe: {timeout: 0.25, level: 3.0, descent_rate: 0.5}
vehicles:
  - id: 0
    mass: 1.0
    inertia: [0.01, 0.05, 0.05]
    initial:
      position: [0.0, 0.0, 60.0]
      attitude: [0.0871557, 0.0, 0.9961947, 0.0]   # 170 deg about y
    observer_initial: {position: [0.0, 0.0, 60.0]}
    # Inner gains far too weak to turn the vehicle over in the tenth of a second before the
    # freeze: the failsafe must find it still past the horizon.
    gains: {K1: [4, 3, 15], K2: [5, 3.5, 8], L1: [10, 15, 16], L2: [16, 36, 60],
            K_xi: [0.001, 0.001, 0.001], k_eps: 0.001, Gamma: [0.02, 0.02, 0.01], lambda: 5}
    trajectory: {type: hover, centre: [0.0, 0.0, 60.0]}
    rotors: {arm_length: 0.2, thrust_coefficient: 1.0e-5, torque_coefficient: 2.0e-7,
             time_constant: 0.03, speed_min: 100.0, speed_max: 700.0}
YAML
"$bin/quad_launch" -s "$work/tilted.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
  --timeout 120 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "loop closed" "$work/rt/logs/plant-0.log" 60
attitude=$(pgrep -f -- "quad_attitude .*--domain $domain( |$)") || fail "no attitude controller"
kill -STOP $attitude
# The plant flies on to the scenario's end on the failsafe alone; then the controller may go.
wait_log " steps in " "$work/rt/logs/plant-0.log" 60
kill -CONT $attitude
set +e; wait $launcher; set -e  # the frozen controller's steps are gaps: its verdict is not ours
python3 - "$work/rt/logs/plant-0.status.json" <<'PY' || fail "the failsafe did not level the tilted vehicle"
import json, sys
v = json.load(open(sys.argv[1]))["vehicles"][0]
f = v["final"]
print(f"failsafe taken at {v['first_failsafe_tilt_deg']:.1f} deg; at the end tilt "
      f"{f['tilt_deg']:.2f} deg, rate {f['rate_rad_s']:.3f} rad/s, z {f['position_m'][2]:.2f} m, "
      f"vz {f['velocity_m_s'][2]:.3f} m/s, phase {v['failsafe']}, crashed {v['crashed']}")
problems = []
if v["failsafe_entries"] != 1: problems.append(f"{v['failsafe_entries']} failsafe entries, expected 1")
if not v["first_failsafe_tilt_deg"] > 120: problems.append("taken when not far past the horizon")
if v["crashed"]: problems.append("crashed")
if v["failsafe"] != "descend": problems.append(f"phase {v['failsafe']} at the end, expected descend")
if not f["tilt_deg"] < 2: problems.append("not level")
if not f["rate_rad_s"] < 0.05: problems.append("still turning")
if not abs(f["velocity_m_s"][2] + 0.5) < 0.05: problems.append("not descending at 0.5 m/s")
# Turning over through the rotors costs height: upside down, full roll torque needs half the
# rotors at their most, a collective at mid-range pushing down (test_failsafe_rotors).
if not f["position_m"][2] > 20: problems.append("fell more than 40 m")
sys.exit("; ".join(problems) if problems else 0)
PY
pass "a vehicle 170 deg from level on rotors: levelled by the failsafe and descending"
