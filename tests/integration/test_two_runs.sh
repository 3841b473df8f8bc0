#!/usr/bin/env bash
# Two runs at once on one DDS domain do not disturb each other (each run's endpoints are in
# its own partition, quad.<run id>): a lock-step paper flight and a lock-step 4-vehicle fleet,
# started together, each equal their reference bit for bit; then a real-time fleet and a
# lock-step paper flight together: both converge, the lock-step one still bit for bit. Each
# heard the other run (logged once, counted in its status) and carried on. A third launcher
# given the real-time run's --run-id while it flies is refused before it starts anything,
# naming a process of that run, and the run flies on undisturbed.
source "$(dirname "$0")/../lib.sh" "$@"
shortened "$src/deploy/scenarios/paper.yaml" 6.0 "$work/paper.yaml"
fleet4 6 "$work/fleet4.yaml"
fleet4 20 "$work/fleet4rt.yaml"
"$bin/quad_reference" -s "$work/paper.yaml" -o "$work/ref_paper" -l warn
"$bin/quad_reference" -s "$work/fleet4.yaml" -o "$work/ref_fleet" -l warn
launch() {  # launch NAME SCENARIO ARGS...: in the background, on the same domain
  local name=$1 scenario=$2; shift 2
  "$bin/quad_launch" -s "$scenario" -o "$work/$name" -D "$domain" --no-figures --timeout 200 \
    --run-id "$name" "$@" > "$work/$name.log" 2>&1 &
}
launch paper "$work/paper.yaml"; a=$!
launch fleet "$work/fleet4.yaml"; b=$!
wait_expect $EXIT_OK $a "$work/paper.log"
wait_expect $EXIT_OK $b "$work/fleet.log"
assert_same_csvs "$work/ref_paper" "$work/paper" > /dev/null
assert_same_csvs "$work/ref_fleet" "$work/fleet" > /dev/null
heard() { status "$work/$1" plant-0 other_runs; }
[ "$(heard paper)" = '["fleet"]' ] || fail "the paper run's plant did not hear the fleet run: $(heard paper)"
[ "$(heard fleet)" = '["paper"]' ] || fail "the fleet run's plant did not hear the paper run: $(heard fleet)"
[ "$(grep -c "another run, 'fleet', is on domain $domain" "$work/paper/logs/plant-0.log")" = 1 ] ||
  fail "the paper run's plant did not log the other run exactly once"

launch rt "$work/fleet4rt.yaml" -m realtime; c=$!
launch paper2 "$work/paper.yaml"; d=$!
sleep 3
set +e
"$bin/quad_launch" -s "$work/paper.yaml" -o "$work/rt_again" -D "$domain" --no-figures \
  --run-id rt > "$work/rt_again.log" 2>&1
rc=$?
set -e
[ $rc = $EXIT_BAD_INPUT ] || { cat "$work/rt_again.log" >&2; fail "a second run with a run id in use: exit $rc, not $EXIT_BAD_INPUT"; }
grep -qE "run id 'rt' is in use on domain $domain by another run: participant '[a-z-]+[0-9]*' \(pid [0-9]+ on host " "$work/rt_again.log" ||
  { cat "$work/rt_again.log" >&2; fail "the refusal does not name the other run's process"; }
[ ! -e "$work/rt_again/logs/plant-0.log" ] || fail "the refused run started processes"
wait_expect $EXIT_OK $d "$work/paper2.log"
wait_realtime $c "$work/rt.log" "$work/rt"
assert_same_csvs "$work/ref_paper" "$work/paper2" > /dev/null
converged "$work/rt" 4 0.05
[ "$(status "$work/rt" recorder other_runs)" = '["paper2"]' ] ||
  fail "the real-time run's recorder did not hear the other run: $(status "$work/rt" recorder other_runs)"
assert_none_left
pass "two runs at once on domain $domain: lock-step ones equal their references bit for bit, the real-time one converged; each heard the other once"
