#!/usr/bin/env bash
# Only the monitor reads `truth`: a probe on the domain lists, through real discovery, every
# reader of a running lock-step run; the only reader of truth, or of its lock-step recording
# feed record_truth, belongs to the recorder, while each controller has the readers docs/design.md
# gives it (so the probe does see them).
source "$(dirname "$0")/../lib.sh" "$@"
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/run" -D "$domain" \
  --no-figures --timeout 120 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "matched;" "$work/run/logs/plant-0.log" 30
"$bin/dds_probe" --domain "$domain" --seconds 3 > "$work/endpoints.txt"
kill -INT $launcher; wait $launcher || true
cat "$work/endpoints.txt"
expect() { grep -qx -- "$1" "$work/endpoints.txt" || fail "no '$1' discovered"; }
# Participants are named ROLE-GROUP by the launcher (the recorder: recorder).
expect "reader measurement observer-0"; expect "reader actuator observer-0"
expect "reader estimate position-0"; expect "reader mission position-0"
expect "reader measurement attitude-0"; expect "reader attitude_setpoint attitude-0"
expect "reader actuator plant-0"; expect "reader record_truth recorder"
expect "writer truth plant-0"; expect "writer record_truth plant-0"; expect "writer actuator attitude-0"
others=$(grep -E '^reader (record_)?truth ' "$work/endpoints.txt" | grep -v ' recorder$' || true)
[ -z "$others" ] || fail "truth is read by a controller: $others"
pass "truth and record_truth have exactly one reader, the recorder's"
