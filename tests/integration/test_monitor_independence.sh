#!/usr/bin/env bash
# The monitor is outside the loop: a lock-step run flies exactly the same trajectory (the
# plant's digest of every state it published, bit for bit) with the monitor, without it, with
# one that joins 1 s late, and with one killed (SIGKILL) half-way; the late one records, from
# the first step it has, the same rows as the full recording; the killed one's CSV holds whole
# lines only (written in whole lines; a part line from a kill inside a write cut back by the
# launcher), of consecutive steps from 0. The event log
# (events.jsonl) names the processes that joined.
source "$(dirname "$0")/../lib.sh" "$@"
# 30 s simulated: the late monitor (1 s after the start) and the kill (0.7 s after the match)
# must come while the plant still flies; lock-step flies 10 s in 0.6 s on a fast machine.
shortened "$src/deploy/scenarios/paper.yaml" 30.0 "$work/paper30.yaml"
run() {  # run NAME ARGS...: a lock-step run into $work/NAME; echoes the launcher's exit status
  local name=$1; shift
  "$bin/quad_launch" -s "$work/paper30.yaml" -o "$work/$name" -D "$domain" --no-figures \
    --timeout 120 "$@" > "$work/$name.log" 2>&1
  echo $?
}
[ "$(run full)" = 0 ] || fail "the run with the monitor failed ($(tail -2 "$work/full.log"))"
[ "$(run alone --no-recorder)" = 0 ] || fail "the run without a monitor failed"
[ "$(run late --start-delay recorder=1)" = 0 ] || fail "the run with a late monitor failed"
# Killed half-way: the launcher reports the failed monitor (exit 1) but the flight finishes.
"$bin/quad_launch" -s "$work/paper30.yaml" -o "$work/killed" -D "$domain" --no-figures \
  --timeout 120 > "$work/killed.log" 2>&1 &
launcher=$!
wait_log "matched;" "$work/killed/logs/plant-0.log" 30
sleep 0.7
pkill -KILL -f -- "quad_recorder .*--domain $domain( |$)" || fail "no recorder to kill"
wait_expect $EXIT_FAILED $launcher "$work/killed.log"
python3 "$src/tests/tools/check_whole_lines.py" "$work/killed/vehicle_0.csv" ||
  fail "the killed monitor left a torn CSV"
[ "$(status "$work/killed" plant-0 finished)" = true ] && [ "$(status "$work/killed" plant-0 steps)" = 30000 ] ||
  fail "the flight did not finish after the monitor died: $(status "$work/killed" plant-0 steps) steps"
d=$(digest "$work/full")
[ -n "$d" ] || fail "no state digest in the plant's log"
for r in alone late killed; do
  [ "$(digest "$work/$r")" = "$d" ] || fail "$r: digest $(digest "$work/$r") != $d with the monitor"
done
# The late monitor's rows equal the full recording's rows of the same steps.
python3 "$src/tests/tools/check_monitor_independence.py" "$work/full/vehicle_0.csv" "$work/late/vehicle_0.csv" || fail "late monitor's rows differ"
# The event log names every process that joined and the writers the monitor matched.
ev="$work/full/events.jsonl"
[ "$(grep -c '"process ready: ' "$ev")" = 4 ] || fail "events.jsonl: expected 4 processes ready: $(cat "$ev")"
for who in observer position attitude recorder; do
  grep -qE "\"process ready: $who(-0)?@" "$ev" || fail "events.jsonl: no '$who' ready"
done
grep -q '"topic":"record_truth"' "$ev" || fail "events.jsonl: no match on record_truth"
pass "same digest $d with, without, late and killed monitor; event log complete"
