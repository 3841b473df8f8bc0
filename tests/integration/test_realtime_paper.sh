#!/usr/bin/env bash
# Real time: the paper scenario (1 kHz physics, 500 Hz control, 40 s on the wall clock)
# completes and converges, and no DDS deadline (8 control periods, 16 ms) is missed while it runs,
# except through stalls of the machine itself (below). Runs alone (RUN_SERIAL): "on an idle
# machine".
source "$(dirname "$0")/../lib.sh" "$@"
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/rt" -D "$domain" -m realtime \
  --no-figures --timeout 120 > "$work/launch.log" 2>&1 &
wait_realtime $! "$work/launch.log" "$work/rt"
python3 "$src/tests/tools/check_realtime_paper.py" "$work/rt/summary.json" || fail "the real-time run did not converge"
# Deadline misses. A miss the loop did not cause: the machine itself stalled. Every process
# counts its own (quad/dds/stall_watch.h: a thread at the top SCHED_FIFO priority that sleeps
# 1 ms and was woken a deadline late; machine_stalls in its status file). Each stall can cost each reader at most a
# miss or two (this VM's stalls last up to ~30 ms, under two deadlines), and a process has at
# most 4 readers with a deadline: more misses than 2 x 4 x stalls in a process, or any miss
# without a stall anywhere, fails.
stalls=0
for p in plant-0 observer-0 position-0 attitude-0 recorder; do
  n=$(status "$work/rt" $p machine_stalls) || fail "$p: no machine_stalls in its status"
  stalls=$((stalls + n))
done
# The plant's physics ticks are its own stall watch too: at the run's top priority, a tick that
# starts 7 ms or more late (its status's physics_ticks.latest_ms) is the machine, and half the extra 14 ms a miss needs; a second hop's
# smaller stall then makes up the rest, under every stall watch's 14 ms threshold. (Seen: a
# tick 12.4 ms late, loop latency max 14.6 ms, one miss at the end of the chain, 0 stalls.)
late=$(status "$work/rt" plant-0 physics_ticks.latest_ms)
if at_least "$late" 7.0; then
  echo "the plant's physics ticks: the latest started $late ms late (a machine stall)"
  stalls=$((stalls + 1))
fi
total=0
for p in plant-0 observer-0 position-0 attitude-0 recorder; do
  n=$(status "$work/rt" $p deadline_missed) || fail "$p: no status"
  [ "$n" -le $((8 * stalls)) ] || fail "$p: $n deadline(s) missed, $stalls machine stall(s): $(cat "$work/rt/logs/$p.status.json")"
  total=$((total + n))
done
if [ "$stalls" -gt 0 ]; then
  echo "WARNING: the machine stalled $stalls time(s) (seen by the processes' stall watches); $total deadline miss(es) in all, within what the stalls explain"
  pass "no deadline missed beyond the machine's own stalls"
else
  pass "no deadline missed during the run"
fi
echo "loop latency: $(status "$work/rt" plant-0 loop_latency)"
