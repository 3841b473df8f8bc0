#!/usr/bin/env bash
# Fault injection at the readers (quad/link_fault.h, fault_gate.h), set from the scenario and
# changed in flight with quadctl:
# (a) lock-step, 1 ms added to every actuator -> plant sample (scenario `faults:`): the same
#     plant state digest as without (lock-step waits; a delay changes only the wall time), and
#     the run is slower by about 1 ms a step;
# (b) lock-step with loss in the scenario is refused before anything starts (exit 2, naming
#     the fault): a lock-step loop would wait forever for the lost sample;
# (c) real time, 4 vehicles: `quadctl fault set --topic measurement --reader observer
#     --vehicle 2 --delay 20ms --jitter 5ms --loss 0.1` shows in the monitor within seconds
#     (that link's latency p50 between 20 and 25 ms and losses counted; the other vehicles'
#     same link untouched), is logged in events.jsonl, and `quadctl fault clear` ends it.
source "$(dirname "$0")/../lib.sh" "$@"
secs() { status "$1" plant-0 wall_s; }  # the plant's loop time, from matched to the last step
shortened "$src/deploy/scenarios/paper.yaml" 2.0 "$work/paper2.yaml"
{ cat "$work/paper2.yaml"; printf 'faults:\n  - {topic: actuator, reader: plant, delay: 0.001}\n'; } > "$work/delayed.yaml"
{ cat "$work/paper2.yaml"; printf 'faults:\n  - {topic: measurement, loss: 0.1}\n'; } > "$work/lossy.yaml"
# 2 s of the paper's flight: flown and recorded whole, still converging (exit 4).
launch_expect $EXIT_NOT_CONVERGED "$work/clean.log" -s "$work/paper2.yaml" -o "$work/clean" -D "$domain" --no-figures --timeout 60
launch_expect $EXIT_NOT_CONVERGED "$work/delayed.log" -s "$work/delayed.yaml" -o "$work/delayed" -D "$domain" --no-figures --timeout 60
[ -n "$(digest "$work/clean")" ] && [ "$(digest "$work/clean")" = "$(digest "$work/delayed")" ] ||
  fail "(a) a delay changed the lock-step numbers: digest $(digest "$work/delayed") != $(digest "$work/clean")"
at_least "$(secs "$work/delayed")" "$(awk -v c="$(secs "$work/clean")" 'BEGIN {print c + 1.5}')" ||
  fail "(a) 2000 steps with 1 ms added each took $(secs "$work/delayed") s, fault-free $(secs "$work/clean") s"
[ "$(status "$work/delayed" plant-0 faults.rules.0)" = "actuator -> plant, every vehicle: delay 1 ms" ] &&
  [ "$(status "$work/delayed" plant-0 faults.version)" = 1 ] ||
  fail "(a) the plant did not have the fault in force: $(status "$work/delayed" plant-0 faults)"
echo "(a) ok: same digest, $(secs "$work/clean") s -> $(secs "$work/delayed") s"
set +e
"$bin/quad_launch" -s "$work/lossy.yaml" -o "$work/lossy" -D "$domain" --no-figures --timeout 60 > "$work/lossy.log" 2>&1
rc=$?
set -e
[ $rc = $EXIT_BAD_INPUT ] || fail "(b) lock-step with loss: exit $rc, expected 2"
grep -q "faults\[0\].*loss needs real time" "$work/lossy.log" || fail "(b) no clear message: $(tail -n 2 "$work/lossy.log")"
[ ! -e "$work/lossy/logs/plant-0.log" ] || fail "(b) processes were started"
echo "(b) ok: $(grep -o 'scenario faults.*' "$work/lossy.log" | head -n 1)"
port=$((18000 + domain))
start_fleet4_dashboard 20 "$port"
sleep 2
fleet_json "$port" > "$work/before.json"
"$bin/quadctl" -D "$domain" fault set --topic measurement --reader observer --vehicle 2 \
  --delay 20ms --jitter 5ms --loss 0.1 > "$work/set.txt" || fail "(c) quadctl fault set failed"
grep -q "measurement -> observer, vehicle 2: delay 20 ms + uniform jitter 5 ms, loss 10 %" "$work/set.txt" ||
  fail "(c) quadctl printed: $(cat "$work/set.txt")"
sleep 2.5  # the latency window (512 samples at 500 Hz) turns over in ~1 s
fleet_json "$port" > "$work/during.json"
"$bin/quadctl" -D "$domain" fault clear > "$work/clear.txt" || fail "(c) quadctl fault clear failed"
grep -q "faults in force (version 3, seed 1): none" "$work/clear.txt" || fail "(c) clear printed: $(cat "$work/clear.txt")"
sleep 2.5
fleet_json "$port" > "$work/after.json"
python3 "$src/tests/tools/check_fault_injection.py" "$work/before.json" "$work/during.json" "$work/after.json" || fail "(c) the injected fault does not show in the monitor as set"
grep -q "measurement -> observer, vehicle 2: delay 20 ms" "$work/rt/events.jsonl" || fail "(c) events.jsonl has no fault"
kill -INT $launcher; wait $launcher || true
pass "faults from the scenario and from quadctl: lock-step numbers unchanged by delay, loss refused there, live faults in the monitor"
