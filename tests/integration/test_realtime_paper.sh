#!/usr/bin/env bash
# Real time: the paper scenario (1 kHz physics, 500 Hz control, 40 s on the wall clock)
# completes and converges, and no DDS deadline (8 control periods, 16 ms) is missed while it runs.
# Runs alone (RUN_SERIAL): "on an idle machine".
source "$(dirname "$0")/lib.sh" "$@"
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/rt" -D "$domain" -m realtime \
  --no-figures --timeout 120 || fail "quad_launch exited $?"
python3 - "$work/rt/summary.json" <<'PY' || fail "the real-time run did not converge"
import json, sys
s = json.load(open(sys.argv[1]))
v = s["vehicles"][0]
assert s["mode"] == "realtime" and s["steps"] == 20000, s
assert v["samples"] >= 0.99 * 20001, v["samples"]
# At 500 Hz the sampled loop's residual is about 2e-4 m (the reference at dt = 2 ms: 1.7e-4).
assert v["err_p"]["final"] < 1e-3 and v["err_p_obs"]["final"] < 1e-4 and v["dq_eps"]["final"] < 1e-3, v
assert v["err_p"]["settling_time"] is not None and v["err_p"]["settling_time"] < 10, v
print("ok: %d samples, final |dp| %.2e m, settled at %.2f s" % (v["samples"], v["err_p"]["final"], v["err_p"]["settling_time"]))
PY
for l in "$work"/rt/logs/{plant-0,observer-0,position-0,attitude-0,recorder}.log; do
  grep -q "status: deadline_missed=0 " "$l" || fail "$(basename "$l"): $(grep -o 'status: .*' "$l")"
done
pass "no deadline missed during the run"
grep -h "loop latency" "$work/rt/logs/plant-0.log" | sed 's/.*loop latency/loop latency/'
