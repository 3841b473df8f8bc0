#!/usr/bin/env bash
# The realistic vehicle (deploy/scenarios/realistic.yaml: rotors with 30 ms motors, drag in
# light turbulence, a 100 Hz position 4 ms late with 1 mm of noise, attitude and gyro noise,
# a drifting gyro bias, retuned gains and the geometric law) flies the paper's reference,
# 16 s of it: in lock-step bit for bit the reference runner, and in real time (physics 1 ms,
# control 2 ms) within 0.1 m after the transient. Real time: runs alone (RUN_SERIAL).
source "$(dirname "$0")/../lib.sh" "$@"
shortened "$src/deploy/scenarios/realistic.yaml" 16.0 "$work/realistic.yaml"
n=$(lockstep_vs_reference lockstep "$work/realistic.yaml")
[ "$(status "$work/lockstep" plant-0 vehicles.id=0.rotors)" = true ] || fail "the plant flew no rotors"
pass "$n vehicle, 16 s: lock-step == reference, bit for bit"
launch_expect $EXIT_OK "$work/realtime.log" -s "$work/realistic.yaml" -o "$work/rt" -D "$domain" \
  -m realtime --no-figures --timeout 120
converged "$work/rt" 1 0.1
python3 "$src/deploy/tail_errors.py" "$work/rt" --after 8 --json > "$work/tail.json"
rms=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['0']['err_p']['rms'])" "$work/tail.json")
at_least 0.1 "$rms" || fail "real time: RMS |dp| after 8 s is $rms m, over 0.1 m"
pass "real time: RMS |dp| after 8 s $rms m; $(status "$work/rt" plant-0 vehicles.id=0.saturated_steps) steps saturated"
