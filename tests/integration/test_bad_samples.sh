#!/usr/bin/env bash
# Bad samples (quad/input_guard.h) in a real-time flight of 4 vehicles: `quadctl inject`
# writes copies of real samples with one thing wrong, one kind per topic and vehicle:
#   measurement NaN (vehicle 0)        -> refused (bad number) by the observer and the attitude controller
#   actuator +inf (vehicle 1)          -> refused by the plant and the observer
#   attitude_setpoint |q| 1.5 (v. 2)   -> refused by the attitude controller
#   estimate 2000 steps back (v. 3)    -> refused by the position controller (lag 500 steps)
#   actuator 100000 steps ahead (v. 0) -> refused by the plant and the observer (lead 500)
#   measurement as vehicle 999         -> refused by the observer and the attitude controller
# Each is counted at its readers and reported to the monitor (/api/fleet links, events.jsonl),
# nothing else is refused, the flight goes on and converges, and no NaN reaches the recording.
# The six injectors joining and leaving never pause the loop: every loop link's longest gap
# between two samples stays under 0.2 s (quadctl is UDP only: docs/operations.md, joining a
# flying run).
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 25 "$port"
sleep 5   # the flight is at step ~2500 (5 s at 500 Hz): "past" has 2000 steps to go back
inject() { "$bin/quadctl" -D "$domain" inject --count 10 --period 0.02 "$@" >> "$work/inject.log" 2>&1 ||
  fail "quadctl inject $* failed: $(tail -n 2 "$work/inject.log")"; }
inject --topic measurement --kind nan --vehicle 0
inject --topic actuator --kind inf --vehicle 1
inject --topic attitude_setpoint --kind quaternion --vehicle 2
inject --topic estimate --kind past --steps 2000 --vehicle 3
inject --topic actuator --kind future --steps 100000 --vehicle 0
inject --topic measurement --kind unknown-vehicle --as-vehicle 999 --vehicle 1
sleep 1   # a link report (5 Hz) after the last one
fleet_json "$port" > "$work/during.json" || fail "no fleet JSON"
wait_realtime $launcher "$work/launch.log" "$work/rt"
python3 "$src/tests/tools/check_bad_samples.py" "$work/during.json" "$work/rt" || fail "bad samples not refused as expected"
grep -q "refused samples (future step" "$work/rt/events.jsonl" || fail "events.jsonl: no refusal event"
pass "bad samples refused, counted, reported; the flight converged"
