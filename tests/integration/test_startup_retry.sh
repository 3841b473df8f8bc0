#!/usr/bin/env bash
# Start-up retries (quad_launch --match-timeout, --startup-retries): a process whose start-up
# does not complete in time exits with status 3, naming what it still lacks; its launcher
# starts it again while retries are left, and the run then flies as if nothing had happened.
# Made deterministic with a two-host deployment on this machine whose second host comes up
# 4 s after the first: the first host's plant, with a 3 s match timeout, gives up at least
# once. (The same mechanism answers Fast DDS 2.9's authentication that sometimes never
# completes: test_security_flight.)
source "$(dirname "$0")/../lib.sh" "$@"
fleet4 1.0 "$work/s.yaml"
cat > "$work/two.yaml" <<YAML
scenario: s.yaml
discovery: multicast
transport: default
hosts:
  - name: a
    address: 127.0.0.1
    run: [plant]
  - name: b
    address: 127.0.0.1
    run: [observer, position, attitude, recorder]
YAML
launch() {  # launch HOST OUT ARGS...
  local h=$1 out=$2; shift 2
  "$bin/quad_launch" --deploy "$work/two.yaml" --host "$h" --domain "$domain" -o "$work/$out" \
    --no-figures --timeout 90 "$@"
}

# Without retries: host a alone fails, and its plant says what it waited for.
set +e
launch a none --match-timeout 2 --startup-retries 0 > "$work/none.log" 2>&1
rc=$?
set -e
[ $rc != 0 ] || fail "host a without its peers and without retries succeeded"
[ "$(status "$work/none" launch-a children.name=plant-a.exit_code)" = 3 ] ||
  fail "the plant did not exit with status 3: $(grep -E 'exited|killed' "$work/none.log" | head -n 3)"
status "$work/none" plant-a startup_missing | grep -q "actuator 0/1" ||
  fail "the plant did not name the missing actuator match: $(status "$work/none" plant-a startup_missing)"
assert_none_left

# With retries: host b comes 4 s after host a; a's plant is started again until b is there.
launch a a --match-timeout 3 --startup-retries 5 > "$work/a.log" 2>&1 &
a=$!
sleep 4
# Host b records the 1 s flight: whole, not converged yet (exit 4); host a has no verdict to
# draw but its plant's (0).
set +e; launch b b > "$work/b.log" 2>&1; rc_b=$?; set -e
[ $rc_b = 4 ] || fail "host b exited $rc_b, expected 4: $(grep -v RTPS_ "$work/b.log" | tail -n 3)"
wait $a || fail "host a failed: $(grep -v RTPS_ "$work/a.log" | tail -n 3)"
restarts=$(status "$work/a" launch-a children.name=plant-a.startup_restarts)
[ "$restarts" -ge 1 ] || fail "the launcher did not start the plant again: $(grep -iE 'start|exit' "$work/a.log" | head -n 5)"
starts=$((restarts + 1))
[ "$(grep -c 'serving 4 vehicle' "$work/a/logs/plant-a.log")" -ge "$starts" ] ||
  fail "the plant's log does not show its $starts starts (it is appended to)"

# The same flight on one host, undisturbed: the same plant state digest.
launch_expect $EXIT_NOT_CONVERGED "$work/plain.log" -s "$work/s.yaml" --domain "$domain" --no-figures --timeout 60 \
  -o "$work/plain"
d=$(digest "$work/plain")
[ -n "$d" ] && [ "$(status "$work/a" plant-a digest)" = "$d" ] ||
  fail "digest after retries $(status "$work/a" plant-a digest) != undisturbed $d"
pass "no retries: exit $rc, the plant named 'actuator 0/1'; with retries: $starts plant starts, digest $d as undisturbed"
