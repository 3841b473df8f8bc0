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

# A duration whose step count overflows long: refused (it once flew "complete" with exit 0 and
# a negative step count).
sed 's/^duration: .*/duration: 1e19/' "$src/deploy/scenarios/paper.yaml" > "$work/huge.yaml"
expect_error "a duration beyond 1e8 steps" "huge.yaml:[0-9]+: duration: more than 1e8 steps" \
  "$bin/quad_reference" --scenario "$work/huge.yaml" --out "$work/huge"
[ ! -e "$work/huge/summary.json" ] || fail "a summary was written for a duration beyond bounds"
expect_error "a vehicle count per process beyond its bound" "vehicles-per-process: Value -1 not in range 0 to 100000" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" -n -1
expect_error "a listening address that is not one" "http-bind: 'not-an-address' is not an IP address" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" -o "$work/bind" --http 8088 --http-bind not-an-address
[ ! -e "$work/bind" ] || fail "a bad --http-bind made the out folder before it was refused"

# Nested aliases ("billion laughs": 10^9 nodes in 9 lines) are refused at once, not after
# minutes at 100 % CPU.
{
  echo "a: &a [x, x, x, x, x, x, x, x, x, x]"
  prev=a
  for c in b c d e f g h i; do
    printf '%s: &%s [' $c $c; for k in 1 2 3 4 5 6 7 8 9; do printf '*%s, ' $prev; done; echo "*$prev]"
    prev=$c
  done
  cat "$src/deploy/scenarios/paper.yaml"
} > "$work/bomb.yaml"
t0=$(date +%s%N)
expect_error "an alias bomb" "bomb.yaml:[0-9]+: the document expands to more than 1000000 nodes" \
  "$bin/quad_reference" --scenario "$work/bomb.yaml" --out "$work/bomb"
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
[ $ms -lt 2000 ] || fail "the alias bomb took $ms ms to refuse (at most 2 s)"
pass "the alias bomb refused in $ms ms"

# A load that does not end (a scenario read from a FIFO no one writes) stops on SIGINT within
# 1 s with exit 130, in the launcher and in a role process, which handle signals themselves.
mkfifo "$work/endless.yaml"
for prog in quad_launch quad_plant; do
  args=(-s "$work/endless.yaml")
  [ $prog = quad_launch ] && args+=(-o "$work/endless_out")
  "$bin/$prog" "${args[@]}" > "$work/endless.txt" 2>&1 &
  pid=$!
  sleep 0.5
  kill -0 $pid 2>/dev/null || { cat "$work/endless.txt" >&2; fail "$prog ended before the signal"; }
  t0=$(date +%s%N)
  kill -INT $pid
  for _ in $(seq 20); do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
  ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  if kill -0 $pid 2>/dev/null; then kill -KILL $pid; fail "$prog still loading 1 s after SIGINT"; fi
  set +e; wait $pid; rc=$?; set -e
  [ $rc = $EXIT_INTERRUPTED ] || fail "$prog stopped while loading: exit $rc, not $EXIT_INTERRUPTED"
  grep -q "stopped while loading its files" "$work/endless.txt" || fail "$prog: no message"
  pass "$prog stopped while loading in $ms ms (exit $rc)"
done

# A folder is one run's: quad_reference into a folder a live run holds is refused, naming
# that run (both once exited 0, with one CSV written by both); --force never clears a folder
# of someone's files (no .quad.lock), in either program.
mkdir -p "$work/busy"
echo other-run > "$work/busy/.quad.lock"
python3 -c 'import fcntl, sys, time; f = open(sys.argv[1], "a"); fcntl.flock(f, fcntl.LOCK_EX); open(sys.argv[2], "w").close(); time.sleep(30)' \
  "$work/busy/.quad.lock" "$work/busy.held" > /dev/null 2>&1 &
holder=$!
for _ in $(seq 100); do [ -e "$work/busy.held" ] && break; sleep 0.05; done
[ -e "$work/busy.held" ] || fail "the lock holder did not take the lock"
expect_error "a folder in use by another run" "is in use by run 'other-run'" \
  "$bin/quad_reference" --scenario "$src/deploy/scenarios/paper.yaml" --out "$work/busy" --force
[ ! -e "$work/busy/vehicle_0.csv" ] || fail "quad_reference wrote into a folder another run holds"
kill $holder; wait $holder 2>/dev/null || true
mkdir -p "$work/mine"
echo "keep" > "$work/mine/thesis.tex"
for prog in quad_reference quad_launch; do
  expect_error "$prog --force on a folder that holds no run" \
    "holds 1 entries \(e.g. thesis.tex\) but no earlier run" \
    "$bin/$prog" --scenario "$src/deploy/scenarios/paper.yaml" --out "$work/mine" --force
  [ -e "$work/mine/thesis.tex" ] || fail "$prog --force removed a file of a folder that held no run"
done
# An earlier run's folder is replaced with --force, and refused without it.
"$bin/quad_reference" -s "$work/short.yaml" -o "$work/again" -l off || [ $? = $EXIT_NOT_CONVERGED ]
expect_error "a second run into a run's folder without --force" "is not empty .*give --force" \
  "$bin/quad_reference" -s "$work/short.yaml" -o "$work/again" -l warn
set +e; "$bin/quad_reference" -s "$work/short.yaml" -o "$work/again" -l off --force; rc=$?; set -e
[ $rc = $EXIT_NOT_CONVERGED ] || fail "quad_reference --force on its own earlier run: exit $rc"
pass "--force replaces a run's folder"
