#!/usr/bin/env python3
"""Check for tests/programs/test_fleet_separation.sh: the fleet's reference run (RUN folder): no
two vehicles closer than 3.5 m, every vehicle converged (final |dp| < 1 mm)."""
import csv, itertools, json, math, sys
d = sys.argv[1]
P = {}
for i in range(8):
    P[i] = [(float(r["p_x"]), float(r["p_y"]), float(r["p_z"])) for r in csv.DictReader(open(f"{d}/vehicle_{i}.csv"))]
closest = min((min(math.dist(p, q) for p, q in zip(P[a], P[b])), a, b) for a, b in itertools.combinations(range(8), 2))
assert closest[0] > 3.5, closest
s = json.load(open(f"{d}/summary.json"))
assert len(s["vehicles"]) == 8 and all(v["err_p"]["final"] < 1e-3 for v in s["vehicles"]), s
print("ok: closest approach %.2f m (vehicles %d and %d); all 8 converged" % closest)
