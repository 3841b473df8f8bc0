#!/usr/bin/env bash
# A recorder started by hand that hears nothing says so. Beside a lock-step flight on this
# host (the launcher's processes reach each other on shared memory and 127.0.0.1 only), a
# second recorder with --udp-only but without --localhost-only never gets a sample: its
# status file says no truth came (first_truth_s null) and that it warned about it (5 s after
# start-up, then every 10 s), and, stopped, it exits non-zero. A third with both flags
# records the flight: its first truth came, and it never warned.
source "$(dirname "$0")/../lib.sh" "$@"
shortened "$src/deploy/scenarios/paper.yaml" 10.0 "$work/paper10.yaml"
start_recorder() {  # start_recorder NAME FLAGS...
  local name=$1; shift
  "$bin/quad_recorder" -s "$work/paper10.yaml" -D "$domain" --run-id quiet --name "$name" \
    -o "$work/$name" --view none --status "$work/$name.status.json" "$@" > "$work/$name.log" 2>&1 &
}
start_recorder deaf --udp-only
deaf=$!
t_deaf=$SECONDS
start_recorder hearing --udp-only --localhost-only
hearing=$!
wait_log "recording 1 vehicle" "$work/deaf.log" 30
wait_log "recording 1 vehicle" "$work/hearing.log" 30
"$bin/quad_launch" -s "$work/paper10.yaml" -o "$work/run" -D "$domain" --run-id quiet --no-figures \
  --timeout 120 > "$work/run.log" 2>&1 || fail "the run failed ($(tail -n 2 "$work/run.log"))"
wait $hearing || fail "the recorder with --localhost-only failed: $(grep -E 'error|warn' "$work/hearing.log" | tail -n 3)"
# The first warning is due 5 s after start-up; give it 7.
while [ $((SECONDS - t_deaf)) -lt 8 ]; do sleep 0.2; done
kill -INT $deaf
rc=0; wait $deaf || rc=$?
[ $rc != 0 ] || fail "the recorder that heard nothing exited 0"
json() { python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1]))[sys.argv[2]]))" "$@"; }
[ "$(json "$work/deaf.status.json" first_truth_s)" = null ] ||
  fail "the deaf recorder got a truth sample: $(json "$work/deaf.status.json" first_truth_s) s"
warned=$(json "$work/deaf.status.json" silence_warnings)
[ "$warned" -ge 1 ] || fail "the deaf recorder never warned (silence_warnings $warned)"
first=$(json "$work/hearing.status.json" first_truth_s)
[ "$first" != null ] || fail "the recorder with --localhost-only got no truth"
[ "$(json "$work/hearing.status.json" silence_warnings)" = 0 ] || fail "the hearing recorder warned"
[ "$(json "$work/hearing.status.json" vehicles_complete)" = 1 ] || fail "the hearing recorder's recording is incomplete"
pass "a recorder that hears nothing warns ($warned warning(s)) and exits $rc; with --localhost-only it records (first truth after $first s)"
