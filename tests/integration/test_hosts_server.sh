#!/usr/bin/env bash
# The three namespace hosts of test_hosts_multicast with multicast off (no multicast route on
# any host) and a Fast DDS discovery server on the control host: the flight converges, and
# every participant found the others through the server. Each host's launcher is started on
# its own host, the control host's with its clock 20 ms off: the monitor estimates the offset
# from the loop's two directions and flags the pair.
source "$(dirname "$0")/../lib.sh" "$@"
source "$(dirname "$0")/netns.sh"
netns_require
command -v fastdds > /dev/null || fail "needs fastdds (Debian package fastdds-tools; deploy/setup.sh installs it)"
netns_deployment 12 "{server: control-host, port: 11811}"
netns_no_multicast
# Each host's launcher started on its host (no --all); the control host's clock 20 ms ahead.
pids=()
for h in control-host monitor-host plant-host; do
  extra=(); [ $h = control-host ] && extra=(--clock-offset 0.02)
  ip netns exec "$(netns_ns $h)" "$bin/quad_launch" --deploy "$work/hosts.yaml" --host $h \
    -o "$work/rt" -D "$domain" -m realtime --no-figures --timeout 120 "${extra[@]}" > "$work/launch-$h.log" 2>&1 &
  pids+=($!)
done
for i in 0 1 2; do wait ${pids[$i]} || fail "launcher $i failed ($(grep -hv RTPS_ "$work"/launch-*.log | tail -n 4))"; done
[ "$(status "$work/rt" launch-plant-host discovery_server)" = "$(netns_addr control-host 2):11811" ] ||
  fail "the launcher did not use the server: $(status "$work/rt" launch-plant-host discovery_server)"
[ -s "$work/rt/logs/discovery.log" ] && grep -qi "server" "$work/rt/logs/discovery.log" || fail "no discovery server log"
cp "$work/launch-plant-host.log" "$work/launch.log"
netns_assert_converged
# The monitor's clock check: the loop's links both ways between the plant's host and the
# controllers' give the round trip and the offset, (L_cp - L_pc) / 2 = -20 ms for the clock
# of plant-host minus control-host's, within 2 ms; the pair is flagged.
pair() { status "$work/rt" recorder "fleet.hosts.pairs.a=control-host$1"; }
echo "hosts: $(pair)"
[ "$(pair .clock_suspect)" = true ] || fail "the 20 ms offset was not flagged: $(pair)"
off=$(pair .clock_offset_us | cut -d. -f1)
[ -n "$off" ] && [ "$off" -gt -22000 ] && [ "$off" -lt -18000 ] || fail "estimated offset '$off' us, expected -20000 +- 2000"
pass "three namespace hosts, no multicast, discovery server: converged; a 20 ms clock offset estimated ($off us) and flagged"
