#!/usr/bin/env bash
# Transport-level loss and delay (lossy_transport.h): every process on UDP only, each
# dropping 20 % of the datagrams it receives (data, heartbeats, acknacks, discovery), or
# handing each on 1 ms late. RELIABLE lock-step traffic is repaired by retransmission: the
# recording equals the fault-free run's bit for bit, only slower. For repairs in milliseconds rather than at the 100 ms periodic heartbeat
# of the lock-step profiles, this run's QoS file has a 5 ms heartbeat and no NACK suppression
# (a lossy link's setting; the default favours a loss-free one).
source "$(dirname "$0")/../lib.sh" "$@"
secs() { status "$1" plant-0 wall_s; }  # the plant's loop time, from matched to the last step
shortened "$src/deploy/scenarios/paper.yaml" 2.0 "$work/paper2.yaml"
sed -e 's|<heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>|<heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod>|g' \
    -e 's|<nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration>|<nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>|g' \
    "$bin/quad_qos.xml" > "$work/lossy_qos.xml"
grep -q "<nanosec>5000000</nanosec></heartbeatPeriod>" "$work/lossy_qos.xml" || fail "the QoS file changed: no lock-step heartbeat to shorten"
run() {  # run NAME ARGS...: 2 s of the paper's flight, flown whole, not converged yet (exit 4)
  local name=$1; shift
  launch_expect $EXIT_NOT_CONVERGED "$work/$name.log" -s "$work/paper2.yaml" -o "$work/$name" -D "$domain" \
    --no-figures --timeout 200 "$@"
}
run shm
run udp -q "$work/lossy_qos.xml" --transport-loss 0
run lossy -q "$work/lossy_qos.xml" --transport-loss 0.2
run delayed -q "$work/lossy_qos.xml" --transport-delay 0.001
d=$(digest "$work/shm")
[ -n "$d" ] || fail "no digest"
for r in udp lossy delayed; do [ "$(digest "$work/$r")" = "$d" ] || fail "$r: digest $(digest "$work/$r") != $d"; done
n=$(assert_same_csvs "$work/shm" "$work/lossy")
assert_same_csvs "$work/shm" "$work/delayed" > /dev/null
python3 "$src/tests/tools/check_transport_loss_1.py" "$work/lossy/logs" || fail "the transport did not drop about 20 % of the datagrams"
# Every datagram 1 ms late: a lock-step step crosses four hops one after the other
# (measurement -> observer -> position -> attitude -> plant), so 2000 steps take at least
# 2000 x 4 x 1 ms = 8 s; the delay really was applied, to every process's input.
python3 "$src/tests/tools/check_transport_loss_2.py" "$work/delayed/logs" "$(secs "$work/delayed")" || fail "the datagrams were not delayed"
echo "2000 lock-step steps: shared memory $(secs "$work/shm") s, UDP $(secs "$work/udp") s, UDP with 20 % dropped $(secs "$work/lossy") s, UDP with every datagram 1 ms late $(secs "$work/delayed") s"
pass "20 % of datagrams dropped, or every datagram 1 ms late: the same numbers bit for bit ($n CSV), only slower"
