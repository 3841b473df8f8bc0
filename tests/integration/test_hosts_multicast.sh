#!/usr/bin/env bash
# Three network-namespace hosts (plant; observer, position and attitude controller; monitor)
# joined by veth links to a bridge, UDP only, multicast discovery: the launcher on the plant's
# host starts the others' launchers (--all), a 4-vehicle real-time flight converges and every
# host's processes took part (their logs are on their host's launcher's side).
source "$(dirname "$0")/../lib.sh" "$@"
source "$(dirname "$0")/netns.sh"
netns_require
netns_deployment 12 multicast
netns_fly
wait_realtime $launcher "$work/launch.log" "$work/rt"
for l in plant-plant-host observer-control-host position-control-host attitude-control-host recorder; do
  [ "$(status "$work/rt" $l finished)" = true ] || fail "$l did not finish: $(tail -n 2 "$work/rt/logs/$l.log")"
done
[ "$(status "$work/rt" plant-plant-host udp_only)" = true ] || fail "the plant was not on UDP only"
netns_assert_converged
# The monitor measured the latency between the hosts both ways; same machine, same clock:
# no offset flagged.
hosts() { status "$work/rt" recorder "fleet.hosts.$1"; }
[ "$(hosts latencies.from=plant-host.latency_p50_us)" != null ] || fail "no host latency in the monitor's status: $(hosts latencies)"
pair=$(hosts pairs.a=control-host) || fail "no clock check in the monitor's status: $(hosts pairs)"
echo "hosts: $pair"
[ "$(hosts pairs.a=control-host.clock_suspect)" = false ] || fail "synchronised clocks flagged: $pair"
# Interrupted on the plant's host, the launcher stops the other hosts' launchers (their
# standard input closes) and they stop their processes: nothing of the run is left anywhere.
mv "$work/rt" "$work/first"
netns_fly
wait_log "loop closed" "$work/rt/logs/plant-plant-host.log" 60
kill -INT $launcher
wait $launcher && fail "an interrupted launcher exited 0" || true
for i in $(seq 50); do
  left=$(for h in plant-host control-host monitor-host; do ip netns pids "$(netns_ns $h)"; done)
  [ -z "$left" ] && break
  sleep 0.1
done
[ -z "$left" ] || fail "processes left on the hosts after the interrupt: $(ps -o pid=,args= -p $(echo $left | tr ' ' ','))"
pass "three namespace hosts, multicast discovery, UDP only: converged; an interrupt stops every host"
