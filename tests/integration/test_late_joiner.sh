#!/usr/bin/env bash
# A service started seconds after the others joins: the position controller starts 3 s late,
# gets its mission by durability (and the samples it missed from the lock-step history), and
# the run completes with exactly the reference's numbers.
source "$(dirname "$0")/lib.sh" "$@"
shortened "$src/deploy/scenarios/paper.yaml" 5.0 "$work/paper5.yaml"
"$bin/quad_reference" -s "$work/paper5.yaml" -o "$work/ref" -l warn
start=$SECONDS
"$bin/quad_launch" -s "$work/paper5.yaml" -o "$work/dist" -D "$domain" --no-figures \
  --start-delay position=3 --timeout 120 || fail "quad_launch exited $?"
[ $((SECONDS - start)) -ge 3 ] || fail "the run finished before the late service started"
grep -q "vehicle 0: mission received" "$work/dist/logs/position-0.log" || fail "no mission at the late position controller"
grep -E "started position-0" -q "$work/dist/logs/../logs/position-0.log" 2>/dev/null || true
assert_same_csvs "$work/ref" "$work/dist" >/dev/null
pass "position controller joined 3 s late; run completed; numbers == reference"
