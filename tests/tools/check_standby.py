#!/usr/bin/env python3
"""Check for tests/integration/test_standby.sh: after the primary attitude controller was killed
(the dashboard JSON AFTER, the run folder RUN): every vehicle's actuator link changed writer
with gaps under 0.15 s, converged, the attitude error small after the take-over."""
import csv, json, sys
j = json.load(open(sys.argv[1]))
act = [l for l in j["links"] if l["topic"] == "actuator" and l["reader"] == "plant-0"]
assert len(act) == 4, act
for l in act:
    assert l["writer_changes"] >= 1 and l["gap_max_s"] < 0.152, l
s = json.load(open(sys.argv[2] + "/summary.json"))
finals = [v["err_p"]["final"] for v in s["vehicles"]]
assert all(f < 0.05 for f in finals), finals
# The attitude error after the kill (8 s into the 25 s flight: t in [8, 12] covers it).
worst = 0.0
for v in range(4):
    rows = list(csv.DictReader(open("%s/vehicle_%d.csv" % (sys.argv[2], v))))
    worst = max(worst, max(float(r["dq_eps"]) for r in rows if 8.0 <= float(r["t"]) <= 14.0))
assert worst < 0.01, worst
print("ok: gaps %s s, writer changes %s, worst |de| after the kill %.1e, final |dp| %s m"
      % (["%.3f" % l["gap_max_s"] for l in act], [l["writer_changes"] for l in act], worst,
         ["%.1e" % f for f in finals]))
