#!/usr/bin/env bash
# A killed child makes the launcher stop the rest and fail; Ctrl-C (SIGINT) to the launcher
# stops every child and it exits 130. Nothing is left running either way.
source "$(dirname "$0")/../lib.sh" "$@"
# 1. SIGKILL the observer mid-flight.
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/kill" -D "$domain" \
  --no-figures --timeout 120 > "$work/launch1.log" 2>&1 &
launcher=$!
wait_log "matched;" "$work/kill/logs/plant-0.log" 30
sleep 0.5
pkill -KILL -f -- "quad_observer .*--domain $domain( |$)" || fail "no observer to kill"
set +e; wait $launcher; rc=$?; set -e
[ $rc -eq $EXIT_FAILED ] || fail "launcher exit status $rc after a child was killed (expected 1)"
[ "$(status "$work/kill" launch children.name=observer-0.signal)" = 9 ] ||
  fail "launcher did not report the killed child: $(grep observer-0 "$work/launch1.log" | tail -n 1)"
for c in plant-0 position-0 attitude-0 recorder; do
  [ "$(status "$work/kill" launch children.name=$c.exited)" = true ] || fail "launcher did not stop $c"
done
[ "$(status "$work/kill" launch exit_code)" = 1 ] || fail "the launcher's status says exit $(status "$work/kill" launch exit_code)"
assert_none_left
pass "killed observer: launcher stopped the rest and exited 1"

# 2. Ctrl-C the launcher mid-flight.
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/int" -D "$domain" \
  --no-figures --timeout 120 > "$work/launch2.log" 2>&1 &
launcher=$!
wait_log "matched;" "$work/int/logs/plant-0.log" 30
sleep 0.5
kill -INT $launcher
set +e; wait $launcher; rc=$?; set -e
[ $rc -eq $EXIT_INTERRUPTED ] || fail "launcher exit status $rc after SIGINT (expected 130)"
assert_none_left
for c in plant-0 observer-0 position-0 attitude-0 recorder; do
  status "$work/int" $c finished > /dev/null || fail "$c did not stop cleanly (no status written at its exit)"
done
pass "SIGINT: every child stopped cleanly, launcher exited 130"
