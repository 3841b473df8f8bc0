#!/usr/bin/env bash
# Two monitors on one lock-step flight: the launcher's recorder and a second one started by
# hand. The second is frozen (SIGSTOP) for 1 s mid-flight; the plant's flow control waits
# for the slower monitor (record_flow.h: progress keyed by monitor and vehicle), so neither
# falls out of the feeds' 512-step history: both recordings are complete and identical. (With
# progress keyed by vehicle only, the plant followed the faster monitor and the frozen one,
# ~3 000 steps behind after 1 s, lost steps and failed.)
source "$(dirname "$0")/../lib.sh" "$@"
shortened "$src/deploy/scenarios/paper.yaml" 10.0 "$work/paper10.yaml"
# A process started by hand joins a run by its run id (the launcher's --run-id).
"$bin/quad_recorder" -s "$work/paper10.yaml" -D "$domain" --run-id two --name monitor-b -o "$work/b" \
  --view none > "$work/b.log" 2>&1 &
second=$!
wait_log "recording 1 vehicle" "$work/b.log" 30
"$bin/quad_launch" -s "$work/paper10.yaml" -o "$work/a" -D "$domain" --run-id two --no-figures \
  --timeout 120 > "$work/a.log" 2>&1 &
launcher=$!
wait_log "matched;" "$work/a/logs/plant-0.log" 30
sleep 0.5
kill -STOP $second
sleep 1.0
kill -CONT $second
wait $launcher || fail "the run failed ($(tail -n 2 "$work/a.log"))"
wait $second || fail "the second monitor failed: $(grep -E 'error|warn' "$work/b.log" | tail -n 3)"
n=$(assert_same_csvs "$work/a" "$work/b")
[ "$(status "$work/a" plant-0 recorder_waits)" -gt 0 ] || fail "the plant never waited for a monitor"
[ "$(status "$work/a" plant-0 recorders_dropped)" = 0 ] ||
  fail "a monitor was dropped: $(grep 'recording flow control' "$work/a/logs/plant-0.log")"
pass "two monitors, one frozen for 1 s: both recordings complete and identical ($n CSV)"
