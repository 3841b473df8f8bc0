#!/usr/bin/env bash
# Secured real-time flights start without a hold. In a secured run the launcher starts the
# processes half a second apart, and a process then sometimes sent to a peer's shared-memory
# port for the first time after the loop had started: Fast DDS 2.9 checks such a port's
# listeners and, when an idle one has not woken since the last check, sleeps a third of the
# transport's healthy_check_timeout_ms in the writing thread (upstream issue
# eProsima/Fast-DDS#6535). With Fast DDS's default, 1000 ms, the loop stopped for 333 ms in 5
# of 8 such runs (loop latency max 255 ms) and 2 of them crashed every vehicle; the QoS file's
# 100 ms makes the hold 33 ms at most. Two secured flights of 8 vehicles at 250 Hz, 4 s each:
# each exits 0, and its longest loop latency on whose way the machine did not stall is under
# 50 ms (a fault-free flight's is about 2 ms).
source "$(dirname "$0")/../lib.sh" "$@"
command -v openssl > /dev/null || fail "needs openssl (deploy/setup.sh installs it)"
"$src/deploy/security/make_security.sh" "$work/sec" > /dev/null || fail "make_security.sh failed"
python3 "$src/deploy/fleet_scenario.py" 8 --duration 4 --control-hz 250 --physics-hz 1000 \
  -o "$work/fleet8.yaml" > /dev/null
maxes=""
for i in 1 2; do
  "$bin/quad_launch" -s "$work/fleet8.yaml" -o "$work/rt$i" -D "$domain" -m realtime --no-recorder \
    --no-figures --timeout 120 --security "$work/sec" > "$work/rt$i.log" 2>&1 ||
    fail "secured real-time flight $i failed ($(grep -v RTPS_ "$work/rt$i.log" | grep -E 'error|crashed' | head -n 3))"
  max=$(status "$work/rt$i" plant-0 loop_latency_outside_stalls.max_us)
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 50000 else 1)" "$max" ||
    fail "flight $i: the loop held for ${max} us (loop latency max outside machine stalls)"
  maxes+=" $max"
done
pass "two secured real-time flights, longest loop latency (us):$maxes"
