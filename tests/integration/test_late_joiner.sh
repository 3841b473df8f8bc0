#!/usr/bin/env bash
# A service started seconds after the others joins: the position controller starts 3 s late,
# gets its mission by durability (and the samples it missed from the lock-step history), and
# the run completes with exactly the reference's numbers.
source "$(dirname "$0")/../lib.sh" "$@"
shortened "$src/deploy/scenarios/paper.yaml" 5.0 "$work/paper5.yaml"
"$bin/quad_reference" -s "$work/paper5.yaml" -o "$work/ref" -l warn
start=$SECONDS
"$bin/quad_launch" -s "$work/paper5.yaml" -o "$work/dist" -D "$domain" --no-figures \
  --start-delay position=3 --timeout 120 || fail "quad_launch exited $?"
[ $((SECONDS - start)) -ge 3 ] || fail "the run finished before the late service started"
[ "$(status "$work/dist" position-0 vehicles.id=0.mission)" = true ] || fail "no mission at the late position controller"
# The position controller really started late: the launcher started it 3 s after the plant
# (its status: each child's start time since the launch), and it still flew every step.
started() { status "$work/dist" launch "children.name=$1.started_s"; }
late=$(awk -v p="$(started position-0)" -v q="$(started plant-0)" 'BEGIN {print p - q}')
at_least "$late" 2.9 || fail "position controller started only $late s after the plant"
[ "$(status "$work/dist" position-0 vehicles.id=0.last_step)" = "$(status "$work/dist" plant-0 steps)" ] ||
  fail "the late position controller did not fly to the last step"
assert_same_csvs "$work/ref" "$work/dist" >/dev/null
pass "position controller joined 3 s late; run completed; numbers == reference"
