#!/usr/bin/env bash
# The fleet's eight trajectories do not collide: in the reference run (the same numbers as the
# distributed lock-step run) no two vehicles ever come within 3.5 m of each other (4.19 m is
# the closest pair: vehicles 0 and 1 during their transients); and every vehicle converges.
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"
"$bin/quad_reference" -s "$src/deploy/scenarios/fleet.yaml" -o "$work/fleet" -d 10 -l warn ||
  fail "quad_reference exited $?"
python3 - "$work/fleet" <<'PY' || fail "fleet separation or convergence"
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
PY
