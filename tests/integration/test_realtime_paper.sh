#!/usr/bin/env bash
# Real time: the paper scenario (1 kHz physics, 500 Hz control, 40 s on the wall clock)
# completes and converges, and no DDS deadline (8 control periods, 16 ms) is missed while it runs,
# except right after a stall of the machine itself (below). Runs alone (RUN_SERIAL): "on an idle
# machine".
source "$(dirname "$0")/../lib.sh" "$@"
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/rt" -D "$domain" -m realtime \
  --no-figures --timeout 120 > "$work/launch.log" 2>&1 &
wait_realtime $! "$work/launch.log" "$work/rt"
python3 "$src/tests/tools/check_realtime_paper.py" "$work/rt/summary.json" || fail "the real-time run did not converge"
# Deadline misses (8 control periods, 16 ms). A miss the loop did not cause: the machine
# itself stalled. Every process's stall watch (quad/dds/stall_watch.h: a thread per CPU at the
# top SCHED_FIFO priority, sleeping 1 ms) notes when a CPU came back after being taken away for
# 2 ms or more; check_deadline_misses.py matches each miss with such a stall in the 32 ms
# before it (or the 8 ms after: the timer that reports it is held up too) and fails on any
# other. Short stalls on two hops add up to a miss that neither explains alone (seen: a physics
# tick 6.8 ms late, one miss at the end of the chain, no stall of 14 ms).
python3 "$src/tests/tools/check_deadline_misses.py" "$work/rt" --deadline-s 0.016 > "$work/misses.json" ||
  fail "a deadline miss the machine's stalls do not explain: $(cat "$work/misses.json")"
misses=$(python3 -c 'import json,sys; print(json.load(sys.stdin)["misses"])' < "$work/misses.json")
if [ "$misses" -gt 0 ]; then
  echo "WARNING: $misses deadline miss(es), each right after a machine stall: $(cat "$work/misses.json")"
  pass "no deadline missed beyond the machine's own stalls"
else
  pass "no deadline missed during the run"
fi
echo "loop latency: $(status "$work/rt" plant-0 loop_latency)"
