#!/usr/bin/env bash
# What DDS Security leaves readable on the wire (governance: discovery, liveliness and topic
# data encrypted, and the RTPS messages protected whole). The same 4-vehicle lock-step flight,
# open and then secure, over UDP on this machine, with every RTPS datagram to the run's domain
# captured on the loopback interface (tests/tools/rtps_sniff.py; root, as CI runs the suite):
# - open: the topic and type names are readable, and no message is protected;
# - secure: no topic or type name anywhere, every message but the participant announcements
#   and the authentication handshake (clear by design) protected, and most of them whole
#   (SRTPS_PREFIX first; the rest is the key exchange, secured submessage by submessage, about
#   1 150 messages whatever the flight; with rtps_protection_kind NONE none is whole);
# - secure with the payloads left to the whole-message protection (make_security.sh
#   --data-protection NONE): the same, nothing readable.
source "$(dirname "$0")/../lib.sh" "$@"
[ "$(id -u)" = 0 ] || fail "needs root to capture the loopback interface (run the suite as root, as CI does)"
sec="$work/sec"
"$src/deploy/security/make_security.sh" "$sec" > /dev/null || fail "make_security.sh failed"
fleet4 1.0 "$work/s.yaml"
cat > "$work/udp.yaml" <<YAML
scenario: s.yaml
discovery: multicast
transport: udp
hosts:
  - name: a
    address: 127.0.0.1
    run: [plant, observer, position, attitude, recorder]
YAML
strings=actuator,measurement,estimate,attitude_setpoint,quad_msgs,Actuator,Measurement
capture() {  # capture NAME LAUNCH-ARGS...: runs the flight under the sniffer, leaves NAME.json
  local name=$1; shift
  python3 "$src/tests/tools/rtps_sniff.py" --out "$work/$name.json" --domain "$domain" \
    --strings "$strings" --ready "$work/$name.ready" --seconds 200 2> "$work/$name.sniff.log" &
  local sniffer=$!
  for _ in $(seq 100); do [ -f "$work/$name.ready" ] && break; kill -0 $sniffer 2>/dev/null || break; sleep 0.1; done
  [ -f "$work/$name.ready" ] || fail "the sniffer did not start: $(cat "$work/$name.sniff.log")"
  # A 1 s flight: flown and recorded whole, not converged yet (exit 4).
  launch_expect $EXIT_NOT_CONVERGED "$work/$name.log" --deploy "$work/udp.yaml" --host a --domain "$domain" \
    -o "$work/$name" --no-figures --timeout 120 "$@"
  kill -TERM $sniffer
  wait $sniffer || fail "the sniffer failed: $(cat "$work/$name.sniff.log")"
}
capture open
capture secure --security "$sec"
"$src/deploy/security/make_security.sh" "$work/sec_np" --data-protection NONE > /dev/null || fail "make_security.sh --data-protection NONE failed"
capture secure_np --security "$work/sec_np"
python3 "$src/tests/tools/check_security_wire.py" "$work/open.json" "$work/secure.json" || fail "the wire check failed"
python3 "$src/tests/tools/check_security_wire.py" "$work/open.json" "$work/secure_np.json" || fail "the wire check failed with --data-protection NONE"
pass "open: names readable; secure (also with --data-protection NONE): nothing readable, every message protected"
