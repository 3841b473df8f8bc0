#!/usr/bin/env bash
# DDS Security refusals (deploy/security/make_security.sh, --security): a process holding the
# monitor's identity cannot create an actuator writer; an expired certificate and one from a
# foreign CA are refused, with Fast DDS's reason in the log; an intruder with no identity
# matches nothing of a secure plant. (The secure flight itself, with an intruder beside it:
# test_security_flight.sh.)
source "$(dirname "$0")/../lib.sh" "$@"
command -v openssl > /dev/null || fail "needs openssl (deploy/setup.sh installs it)"
sec="$work/sec"
"$src/deploy/security/make_security.sh" "$sec" > /dev/null || fail "make_security.sh failed"
# The fleet's first 4 vehicles, 2 s in lock-step.
fleet4 2.0 "$work/paper2.yaml"
# The monitor's identity and permissions used by an attitude controller: no actuator writer.
mon="$work/monitor_as_attitude"
cp -r "$sec" "$mon"
for f in cert.pem key.pem; do cp "$sec/recorder.$f" "$mon/attitude.$f"; done
cp "$sec/recorder_permissions.smime" "$mon/attitude_permissions.smime"
set +e
"$bin/quad_attitude" --scenario "$work/paper2.yaml" --domain "$domain" --security "$mon" --match-timeout 5 > "$work/monitor_as_attitude.log" 2>&1
rc=$?; set -e
[ $rc != 0 ] || fail "a process with the monitor's identity ran as an attitude controller"
grep -q "cannot create a writer on 'actuator'" "$work/monitor_as_attitude.log" ||
  fail "no clear refusal of the actuator writer: $(grep -v RTPS_ "$work/monitor_as_attitude.log" | tail -n 3)"
echo "ok: the monitor's identity cannot create an actuator writer (exit $rc)"

# An expired certificate (valid for 0 days) for the plant: refused when the participant starts.
exp="$work/expired"
cp -r "$sec" "$exp"
openssl req -new -key "$exp/plant.key.pem" -out "$work/plant.csr" -subj "/CN=quad-plant" 2> /dev/null
openssl x509 -req -in "$work/plant.csr" -CA "$sec/ca.cert.pem" -CAkey "$sec/ca.key.pem" -out "$exp/plant.cert.pem" -days 0 2> /dev/null
sleep 1.1
set +e
"$bin/quad_plant" --scenario "$work/paper2.yaml" --domain "$domain" --security "$exp" --match-timeout 5 > "$work/expired.log" 2>&1
rc=$?; set -e
[ $rc != 0 ] || fail "a plant with an expired certificate ran"
grep -q "security: identity, permissions or governance refused" "$work/expired.log" ||
  fail "no clear refusal of the expired certificate: $(grep -v RTPS_ "$work/expired.log" | tail -n 3)"
grep -q "certificate has expired" "$work/expired.log" || fail "Fast DDS did not say the certificate expired"
echo "ok: an expired certificate is refused (exit $rc): $(grep -o 'Invalidation error of certificate *(certificate has expired)' "$work/expired.log")"

# A foreign CA: a complete set of its own; its plant never matches the run's observer.
"$src/deploy/security/make_security.sh" "$work/foreign" > /dev/null
"$bin/quad_observer" --scenario "$work/paper2.yaml" --domain "$domain" --security "$sec" \
  --expect measurement=1 --match-timeout 6 > "$work/observer.log" 2>&1 &
observer=$!
set +e
"$bin/quad_plant" --scenario "$work/paper2.yaml" --domain "$domain" --security "$work/foreign" \
  --expect measurement=1 --match-timeout 6 > "$work/foreign.log" 2>&1
rc=$?; wait $observer; rco=$?; set -e
[ $rc != 0 ] && [ $rco != 0 ] || fail "a plant of a foreign CA matched the run's observer (exit $rc, $rco)"
grep -q "certificate signature failure" "$work/observer.log" "$work/foreign.log" || fail "no certificate refusal logged for the foreign CA"
echo "ok: a foreign CA's participant is refused (plant exit $rc, observer exit $rco): certificate signature failure"

# No identity at all: an attitude controller in plain DDS beside a secure plant. Neither
# matches the other, so its actuator commands never reach the plant (and it sees none of the
# plant's measurements). One secure participant only, so no secure handshake is involved
# (test_security_flight.sh flies the whole secure run beside such an intruder).
"$bin/quad_plant" --scenario "$work/paper2.yaml" --domain "$domain" --security "$sec" \
  --expect actuator=1 --match-timeout 6 --status "$work/secure_plant.status.json" > "$work/secure_plant.log" 2>&1 &
plant=$!
set +e
"$bin/quad_attitude" --scenario "$work/paper2.yaml" --domain "$domain" --name intruder \
  --expect actuator=1 --expect measurement=1 --match-timeout 6 --status "$work/intruder.status.json" \
  > "$work/intruder.log" 2>&1
rc=$?; wait $plant; rcp=$?; set -e
[ $rc != 0 ] && [ $rcp != 0 ] || fail "the intruder and the secure plant matched (exit $rc, $rcp)"
missing() { python3 "$src/tests/tools/status.py" "$work/$1.status.json" startup_missing; }
missing intruder | grep -q "actuator 0/1" || fail "the intruder's actuator writer matched someone: $(missing intruder)"
missing secure_plant | grep -q "actuator 0/1" || fail "the secure plant's actuator reader matched someone: $(missing secure_plant)"
[ "$(python3 "$src/tests/tools/status.py" "$work/secure_plant.status.json" startup_complete)" = false ] ||
  fail "the secure plant got past its start-up"
echo "ok: an intruder without an identity matches nothing (its actuator writer 0/1, the plant's reader 0/1)"
pass "monitor identity on actuator, expired and foreign certificates refused, intruder unmatched"
