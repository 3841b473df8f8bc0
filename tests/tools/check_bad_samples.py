#!/usr/bin/env python3
"""Check for tests/integration/test_bad_samples.sh: each kind of bad sample injected was refused at
exactly the expected readers (the dashboard JSON taken during the flight, DURING; the run folder
RUN), nothing else refused, the recording finite."""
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
# The loop never paused while the injectors joined and left: every loop link's longest gap
# between two samples (its last report in links.csv) under 0.2 s, where a 500 Hz link's
# samples are 2 ms apart. (A joining participant on shared memory paused a loop writer for
# 0.334 s at its first sample, Fast DDS 2.9's port health check: quadctl is UDP only.)
last = {}
for row in csv.DictReader(open(sys.argv[2] + "/links.csv")):
    last[(row["topic"], row["reader"], row["vehicle"])] = float(row["gap_max_s"])
assert len(last) >= 24, ("links.csv: fewer loop links than 6 readers x 4 vehicles", sorted(last))
paused = {k: g for k, g in last.items() if g >= 0.2}
assert not paused, ("the loop paused (longest gap between two samples, s)", paused)
s = json.load(open(sys.argv[2] + "/summary.json"))
finals = [v["err_p"]["final"] for v in s["vehicles"]]
assert len(finals) == 4 and all(f < 0.05 for f in finals), finals
for path in glob.glob(sys.argv[2] + "/vehicle_*.csv"):
    rows = list(csv.reader(open(path)))
    for row in rows[1:]:
        assert all(math.isfinite(float(x)) for x in row), (path, row)
print("ok: refused %d samples (%s); longest loop gap %.3f s; final |dp| %s m; recordings finite"
      % (total, ", ".join("%s at %s v%d: %s" % (k[0], k[1], k[2], r) for k, r in sorted(got.items())),
         max(last.values()), ["%.1e" % f for f in finals]))
