#!/usr/bin/env bash
# The 8-vehicle fleet in lock-step. One process per role for all vehicles flies 10 s and equals
# the reference bit for bit; every vehicle converges. One process per role per vehicle
# (8 x 4 + recorder = 33 processes, slow on 2 cores) flies the first 3 s, which must equal the
# first 3 s of the one-process run bit for bit (the run is causal: a longer run's first steps
# are the shorter run's).
source "$(dirname "$0")/../lib.sh" "$@"
shortened "$src/deploy/scenarios/fleet.yaml" 10.0 "$work/fleet10.yaml"
shortened "$src/deploy/scenarios/fleet.yaml" 3.0 "$work/fleet3.yaml"
"$bin/quad_reference" -s "$work/fleet10.yaml" -o "$work/ref" -d 10 -l warn
"$bin/quad_launch" -s "$work/fleet10.yaml" -o "$work/one" -D "$domain" -d 10 \
  --no-figures --timeout 300 || fail "one process per role: quad_launch exited $?"
# 3 s: flown and recorded whole, every vehicle within 0.5 m of its reference (exit 0).
launch_expect $EXIT_OK "$work/each.log" -s "$work/fleet3.yaml" -o "$work/each" -D "$domain" -d 10 \
  --vehicles-per-process 1 --no-figures --timeout 400
[ "$(ls "$work/each/logs" | grep -c '^plant-[0-9]*\.status\.json$')" -eq 8 ] || fail "expected 8 plant processes"
# Each process's status gives its sample sets' part size (sample_set.h, set_part_vehicles):
# 8 vehicles go in one part, a process of one vehicle has parts of one.
[ "$(status "$work/one" plant-0 set_part_vehicles)" = 8 ] || fail "one process per role: parts of $(status "$work/one" plant-0 set_part_vehicles), not 8"
[ "$(status "$work/each" attitude-5 set_part_vehicles)" = 1 ] || fail "per vehicle: parts of $(status "$work/each" attitude-5 set_part_vehicles), not 1"
n1=$(assert_same_csvs "$work/ref" "$work/one")
[ "$n1" -eq 8 ] || fail "expected 8 vehicles, got $n1"
mkdir -p "$work/one3"
for f in "$work"/one/vehicle_*.csv; do head -n 302 "$f" > "$work/one3/$(basename "$f")"; done  # header + steps 0..3000 by 10
n2=$(assert_same_csvs "$work/one3" "$work/each")
[ "$n2" -eq 8 ] || fail "expected 8 vehicles, got $n2"
[ "$(wc -l < "$work/each/vehicle_7.csv")" -eq 302 ] || fail "the per-vehicle run did not record 3 s"
# By 10 s every vehicle is within 1 cm of its reference and its observer within 1 mm.
converged "$work/one" 8 0.01 --err-p-obs 1e-3 --settled-by 8
pass "8 vehicles: per-role == per-vehicle processes == reference, bit for bit"
