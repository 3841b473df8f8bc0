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
# The position controller really started late: its first log line comes well after the plant's
# (3 s later less the plant's own start-up, a few tenths of a second; without the delay, ~0 s).
first() { grep -v RTPS_ "$1" | head -n 1 | sed 's/^\[\([0-9:.]*\)\].*/\1/' | awk -F: '{print $1*3600+$2*60+$3}'; }
late=$(python3 -c "print($(first "$work/dist/logs/position-0.log") - $(first "$work/dist/logs/plant-0.log"))")
python3 -c "import sys; sys.exit(0 if $late >= 2.0 else 1)" || fail "position controller started only $late s after the plant"
assert_same_csvs "$work/ref" "$work/dist" >/dev/null
pass "position controller joined 3 s late; run completed; numbers == reference"
