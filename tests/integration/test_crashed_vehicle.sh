#!/usr/bin/env bash
# A vehicle that cannot fly (vehicle 1 of four starts spinning at 990 rad/s: one step takes it
# past the plant's 1e3 rad/s bound) ends the run with one verdict, its crash, in both modes:
# the plant holds it and it is done (the loop no longer waits for its commands, no failsafe
# flaps on it); the other three fly to the end and are recorded whole; the launcher exits 1
# with the crash as the run's only failure (before: lock-step stalled 10 s later at step 21
# waiting for a command the input guard refused, real time flew on with the failsafe flapping).
source "$(dirname "$0")/../lib.sh" "$@"
fleet4 4 "$work/fleet4.yaml"
python3 - "$work/fleet4.yaml" <<'PY'
import sys
path = sys.argv[1]
text = open(path).read()
one = "  - id: 1\n    initial: {position: [-5.5, -0.5, 0]}"
assert one in text, "fleet.yaml changed: vehicle 1's initial position"
open(path, "w").write(text.replace(one, one[:-1] + ", angular_velocity: [990, 0, 0]}"))
PY
for mode in lockstep realtime; do
  launch_expect $EXIT_FAILED "$work/$mode.log" -s "$work/fleet4.yaml" -m $mode -D "$domain" \
    -o "$work/$mode" --no-figures --view log
  python3 - "$work/$mode" <<'PY' || fail "$mode: not one consistent verdict"
import json, sys
run = sys.argv[1]
plant = json.load(open(f"{run}/logs/plant-0.status.json"))
verdict = json.load(open(f"{run}/logs/launch.status.json"))["verdict"]
summary = json.load(open(f"{run}/summary.json"))
one = {v["id"]: v for v in plant["vehicles"]}[1]
assert plant["crashed_vehicles"] == 1 and one["crashed"], plant["crashes"]
assert one["failsafe_entries"] == 0, f"the failsafe flapped on the crashed vehicle: {one}"
assert plant["stall"] is None, plant["stall"]
assert len(verdict["failures"]) == 1 and verdict["failures"][0].startswith("vehicle 1 at step 1:"), verdict
assert verdict["gaps"] == [] and verdict["unsettled"] == [], verdict
whole = [v["id"] for v in summary["vehicles"] if v["complete"]]
assert whole == [0, 2, 3], f"recorded whole: {whole}"
print(f"ok: {verdict['failures'][0]}")
PY
done
pass "a crashed vehicle is the run's one verdict, in lock-step and real time"
