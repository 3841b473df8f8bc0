#!/usr/bin/env bash
# Bad files and flags: one clear message naming what and where, a non-zero exit, no output.
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"

expect_error() {  # expect_error WHAT PATTERN COMMAND...
  local what=$1 pattern=$2; shift 2
  set +e
  "$@" > "$work/out.txt" 2>&1
  local rc=$?
  set -e
  [ $rc -ne 0 ] || fail "$what: exit status 0"
  grep -qE -- "$pattern" "$work/out.txt" || { cat "$work/out.txt" >&2; fail "$what: no message matching '$pattern'"; }
  pass "$what (exit $rc): $(grep -E -- "$pattern" "$work/out.txt" | head -n 1)"
}

sed 's/K1: \[4, 3, 15\]/K1: [4, 0, 15]/' "$src/deploy/scenarios/paper.yaml" > "$work/bad_gain.yaml"
expect_error "gain not positive definite" \
  "bad_gain.yaml:[0-9]+: vehicles\[0\]\.gains\.K1: must be symmetric positive definite" \
  "$bin/quad_reference" --scenario "$work/bad_gain.yaml" --out "$work/out1"
[ ! -e "$work/out1/vehicle_0.csv" ] || fail "a CSV was written for a bad scenario"

sed 's/^dt: 0.001/dt: -1/' "$src/deploy/scenarios/paper.yaml" > "$work/bad_dt.yaml"
expect_error "negative dt" "bad_dt.yaml:[0-9]+: dt: must be > 0" \
  "$bin/quad_reference" --scenario "$work/bad_dt.yaml" --out "$work/out2"

expect_error "missing scenario file" "nope.yaml: cannot open scenario file" \
  "$bin/quad_reference" --scenario "$work/nope.yaml" --out "$work/out3"
expect_error "missing required flag" "--out is required" \
  "$bin/quad_reference" --scenario "$src/deploy/scenarios/paper.yaml"
expect_error "bad decimation" "decimate" \
  "$bin/quad_reference" --scenario "$src/deploy/scenarios/paper.yaml" --out "$work/o" --decimate 0
expect_error "figures of a folder without recordings" "no vehicle_\*.csv recordings" \
  "$bin/quad_figures" "$work"
echo "not,a,recording" > "$work/vehicle_9.csv"
expect_error "figures of a file that is not a recording" "not a recording" \
  "$bin/quad_figures" "$work"
# A flight that ends off its reference is not a success: 1 s of the paper's flight ends about
# 2 m off, beyond converge_within (0.5 m): exit 4, as quad_launch, with the summary saying so.
sed 's/^duration: .*/duration: 1.0/' "$src/deploy/scenarios/paper.yaml" > "$work/short.yaml"
set +e
"$bin/quad_reference" --scenario "$work/short.yaml" --out "$work/short" -l error > "$work/short.txt" 2>&1
rc=$?
set -e
[ $rc = $EXIT_NOT_CONVERGED ] || fail "a flight that did not converge: exit $rc, not 4"
grep -q "vehicle(s) 0 ended farther than converge_within" "$work/short.txt" || fail "no message naming the vehicle"
python3 -c "import json, sys; sys.exit(json.load(open('$work/short/summary.json'))['converged'] is not False)" ||
  fail "summary.json does not say converged: false"
pass "a flight that did not converge exits 4"
"$bin/quad_reference" --help | grep -q -- "--decimate" || fail "--help does not document --decimate"
"$bin/quad_figures" --help | grep -q -- "--out" || fail "quad_figures --help does not document --out"
pass "help texts"
