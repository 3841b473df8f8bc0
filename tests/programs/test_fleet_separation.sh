#!/usr/bin/env bash
# The fleet's eight trajectories do not collide: in the reference run (the same numbers as the
# distributed lock-step run) no two vehicles ever come within 3.5 m of each other (4.19 m is
# the closest pair: vehicles 0 and 1 during their transients); and every vehicle converges.
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"
"$bin/quad_reference" -s "$src/deploy/scenarios/fleet.yaml" -o "$work/fleet" -d 10 -l warn ||
  fail "quad_reference exited $?"
python3 "$src/tests/tools/check_fleet_separation.py" "$work/fleet" || fail "fleet separation or convergence"
