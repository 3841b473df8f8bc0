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
wait $launcher || fail "the run failed ($(tail -n 2 "$work/launch.log"))"
python3 - "$work/during.json" "$work/rt" <<'PY' || fail "bad samples not refused as expected"
import csv, glob, json, math, sys
fleet = json.load(open(sys.argv[1]))
got = {}
for l in fleet["links"]:
    r = {k: v for k, v in l["rejected"].items() if k != "total" and v > 0}
    if r:
        got[(l["topic"], l["reader"].split("-")[0], l["vehicle"])] = r
# (topic, reader role, vehicle) -> the kind refused; 10 written each, all of them on this
# machine's loopback (a sample can only be missed if a newer one overwrote it first).
expected = {
    ("measurement", "observer", 0): "bad number", ("measurement", "attitude", 0): "bad number",
    ("actuator", "plant", 1): "bad number", ("actuator", "observer", 1): "bad number",
    ("attitude_setpoint", "attitude", 2): "quaternion norm",
    ("estimate", "position", 3): "past step",
    ("actuator", "plant", 0): "future step", ("actuator", "observer", 0): "future step",
    ("measurement", "observer", 999): "unknown vehicle", ("measurement", "attitude", 999): "unknown vehicle",
}
for key, kind in expected.items():
    r = got.get(key, {})
    assert r.get(kind, 0) >= 8 and set(r) == {kind}, (key, kind, r)
assert set(got) == set(expected), ("refused where nothing was injected", sorted(set(got) - set(expected)))
total = fleet["fleet"]["rejected"]["total"]
assert total == sum(sum(r.values()) for r in got.values()), total
s = json.load(open(sys.argv[2] + "/summary.json"))
finals = [v["err_p"]["final"] for v in s["vehicles"]]
assert len(finals) == 4 and all(f < 0.05 for f in finals), finals
for path in glob.glob(sys.argv[2] + "/vehicle_*.csv"):
    rows = list(csv.reader(open(path)))
    for row in rows[1:]:
        assert all(math.isfinite(float(x)) for x in row), (path, row)
print("ok: refused %d samples (%s); final |dp| %s m; recordings finite"
      % (total, ", ".join("%s at %s v%d: %s" % (k[0], k[1], k[2], r) for k, r in sorted(got.items())),
         ["%.1e" % f for f in finals]))
PY
grep -q "measurement: vehicle 0: refused a sample of step [0-9]*: bad number" "$work/rt/logs/observer-0.log" ||
  fail "the observer did not log its refusal: $(grep -i refused "$work/rt/logs/observer-0.log" | head -n 2)"
grep -q "refused samples (future step" "$work/rt/events.jsonl" || fail "events.jsonl: no refusal event"
pass "bad samples refused, counted, reported; the flight converged"
