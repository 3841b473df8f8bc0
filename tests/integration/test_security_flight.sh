#!/usr/bin/env bash
# A secure flight (deploy/security/make_security.sh, --security): a secure lock-step run of 4
# vehicles flies 10 s with the plant state digest of an open one and converges; a participant
# without an identity of the run's CA, beside it, never sees a sample and its actuator
# commands never reach the plant. With the topics' payloads left to the whole-message
# protection (make_security.sh --data-protection NONE) the secure run gives the same digest. In about 1 secure start in 5 here two of Fast DDS 2.9's participants never
# complete their authentication; the launcher then starts them again (--startup-retries, whose
# mechanism test_startup_retry checks deterministically): the test reports how often.
source "$(dirname "$0")/../lib.sh" "$@"
command -v openssl > /dev/null || fail "needs openssl (deploy/setup.sh installs it)"
sec="$work/sec"
"$src/deploy/security/make_security.sh" "$sec" > /dev/null || fail "make_security.sh failed"
# The fleet's first 4 vehicles, 10 s in lock-step.
fleet4 10.0 "$work/paper2.yaml"
run() {  # run NAME ARGS...
  local name=$1; shift
  "$bin/quad_launch" -s "$work/paper2.yaml" -o "$work/$name" -D "$domain" --no-figures --timeout 120 "$@" \
    > "$work/$name.log" 2>&1 || fail "$name failed ($(grep -v RTPS_ "$work/$name.log" | tail -n 3))"
}
run open
# The secure run, with an intruder beside it: an attitude controller of the same scenario
# with no identity (plain DDS) on the same domain, in the run's partition (its run id), which
# would write actuator commands.
"$bin/quad_attitude" --scenario "$work/paper2.yaml" --domain "$domain" --run-id secure --name intruder \
  --expect actuator=1 --match-timeout 280 --status "$work/intruder.status.json" > "$work/intruder.log" 2>&1 &
intruder=$!
run secure --security "$sec" --run-id secure
[ "$(status "$work/secure" plant-0 security_role)" = plant ] || fail "the plant did not run secure"
d=$(digest "$work/open")
[ -n "$d" ] && [ "$(digest "$work/secure")" = "$d" ] || fail "secure digest $(digest "$work/secure") != open $d"
# By 10 s every vehicle is within 1 cm of its reference, its observer within 1 mm.
converged "$work/secure" 4 0.01 --err-p-obs 1e-3
[ "$(status "$work/secure" plant-0 rejected_commands)" = 0 ] || fail "the plant rejected commands: $(status "$work/secure" plant-0 rejected_commands)"
# The intruder, stopped once the secure run is over, never got past its start-up.
kill -0 $intruder 2>/dev/null || fail "the intruder ended by itself: $(tail -n 2 "$work/intruder.log")"
kill -TERM $intruder
set +e; wait $intruder; rc=$?; set -e
[ $rc = $EXIT_OK ] || fail "the intruder exited with status $rc on SIGTERM"
python3 "$src/tests/tools/status.py" "$work/intruder.status.json" startup_missing | grep -q "actuator 0/1" ||
  fail "the intruder's actuator writer matched someone: $(grep -v RTPS_ "$work/intruder.log" | tail -n 2)"
retries=$(status "$work/secure" launch startup_restarts)
"$src/deploy/security/make_security.sh" "$work/sec_np" --data-protection NONE > /dev/null || fail "make_security.sh --data-protection NONE failed"
grep -q "<data_protection_kind>NONE</data_protection_kind>" "$work/sec_np/governance.xml" || fail "--data-protection NONE: not in the governance"
run secure_np --security "$work/sec_np"
[ "$(digest "$work/secure_np")" = "$d" ] || fail "secure (payload NONE) digest $(digest "$work/secure_np") != open $d"
pass "secure run, digest $d as the open run (start-up retries: $retries; with --data-protection NONE: $(status "$work/secure_np" launch startup_restarts)); the intruder matched nobody"
