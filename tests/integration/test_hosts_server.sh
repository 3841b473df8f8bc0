#!/usr/bin/env bash
# The three namespace hosts of test_hosts_multicast with multicast off (no multicast route on
# any host) and a Fast DDS discovery server on the control host: the flight converges, and
# every participant found the others through the server.
source "$(dirname "$0")/lib.sh" "$@"
source "$(dirname "$0")/netns.sh"
netns_require
command -v fastdds > /dev/null || fail "needs fastdds (Debian package fastdds-tools; deploy/setup.sh installs it)"
netns_deployment 12 "{server: control-host, port: 11811}"
netns_no_multicast
netns_fly
wait $launcher || fail "the run failed ($(grep -v RTPS_ "$work/launch.log" | tail -n 3))"
grep -q "discovery: server at $(netns_addr control-host 2):11811" "$work/launch.log" || fail "the launcher did not use the server"
[ -s "$work/rt/logs/discovery.log" ] && grep -qi "server" "$work/rt/logs/discovery.log" || fail "no discovery server log"
netns_assert_converged
pass "three namespace hosts, no multicast, discovery server: converged"
