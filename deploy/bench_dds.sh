#!/usr/bin/env bash
# Distributed-system benchmark, all measured in one run on this machine:
#   1. the Fast DDS hop floor: ping-pong between two processes (same QoS, transports and
#      handler model as the services); a lock-step step needs 4 sequential hops = 2 round trips;
#   2. lock-step throughput: the paper scenario (1 vehicle, 10 s) and the fleet (8 vehicles,
#      5 s), one process per role, in steps per second, against the floor;
#   3. real-time end-to-end loop latency (measurement sent -> its actuator command in at the
#      plant) at 500 Hz, 1 and 8 vehicles, 20 s each.
# Usage: deploy/bench_dds.sh [--out DIR]   (default out/bench); prints a table, writes
# DIR/bench_dds.csv. Takes about 2 minutes. Build first (deploy/setup.sh).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$here/out/bench
case "${1:-}" in
  -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --out) out=${2:?--out needs a folder} ;;
  "") ;;
  *) echo "bench_dds.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac
bin=${BUILD_DIR:-$here/build}/bin
for exe in dds_pingpong quad_launch; do
  [ -x "$bin/$exe" ] || { echo "bench_dds.sh: $bin/$exe missing: build first (deploy/setup.sh)" >&2; exit 2; }
done
mkdir -p "$out"
work=$(mktemp -d); trap 'pkill -f -- "--domain 41( |$)" 2>/dev/null || true; rm -rf "$work"' EXIT
domain=41

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/{print $2}') GiB, $(uname -r)"
echo "[1/5] ping-pong floor (20000 round trips)"
"$bin/dds_pingpong" pong --domain $domain > "$work/pong.log" 2>&1 &
pong=$!
pp=$("$bin/dds_pingpong" ping --domain $domain -n 20000 2>/dev/null | grep round_trips)
kill -INT $pong; wait $pong || true
rtt50=$(sed 's/.*p50_us=\([0-9.]*\).*/\1/' <<< "$pp"); rtt99=$(sed 's/.*p99_us=\([0-9.]*\).*/\1/' <<< "$pp")
rttmean=$(sed 's/.*mean_us=\([0-9.]*\).*/\1/' <<< "$pp")
floor=$(python3 -c "print(round(1e6 / (2 * $rttmean)))")

steps_of() { grep -o '([0-9]* steps/s)' "$1/logs/plant-0.log" | tr -dc 0-9; }
lat_of() { grep -o 'loop latency p50 [0-9]* us, p99 [0-9]* us, max [0-9]* us' "$1/logs/plant-0.log" | sed 's/loop latency //'; }
sed "s/^duration: .*/duration: 10.0/" "$here/deploy/scenarios/paper.yaml" > "$work/paper10.yaml"
sed "s/^duration: .*/duration: 5.0/" "$here/deploy/scenarios/fleet.yaml" > "$work/fleet5.yaml"
sed "s/^duration: .*/duration: 20.0/" "$here/deploy/scenarios/paper.yaml" > "$work/paper20.yaml"
sed "s/^duration: .*/duration: 20.0/" "$here/deploy/scenarios/fleet.yaml" > "$work/fleet20.yaml"
echo "[2/5] lock-step, 1 vehicle (paper, 10 s)"
"$bin/quad_launch" -s "$work/paper10.yaml" -o "$work/ls1" -D $domain --no-figures -d 100 > "$work/launch.log" 2>&1 || { cat "$work/launch.log" >&2; exit 1; }
echo "[3/5] lock-step, 8 vehicles (fleet, 5 s)"
"$bin/quad_launch" -s "$work/fleet5.yaml" -o "$work/ls8" -D $domain --no-figures -d 100 > "$work/launch.log" 2>&1 || { cat "$work/launch.log" >&2; exit 1; }
echo "[4/5] real time 500 Hz, 1 vehicle (paper, 20 s)"
"$bin/quad_launch" -s "$work/paper20.yaml" -o "$work/rt1" -D $domain -m realtime --no-figures -d 100 > "$work/launch.log" 2>&1 || { cat "$work/launch.log" >&2; exit 1; }
echo "[5/5] real time 500 Hz, 8 vehicles (fleet, 20 s)"
"$bin/quad_launch" -s "$work/fleet20.yaml" -o "$work/rt8" -D $domain -m realtime --no-figures -d 100 > "$work/launch.log" 2>&1 || { cat "$work/launch.log" >&2; exit 1; }
s1=$(steps_of "$work/ls1"); s8=$(steps_of "$work/ls8")
pct=$(python3 -c "print(round(100 * $s1 / $floor))")
{
  echo "what,value"
  echo "ping-pong round trip p50 [us],$rtt50"
  echo "ping-pong round trip p99 [us],$rtt99"
  echo "four-hop floor [steps/s],$floor"
  echo "lock-step 1 vehicle [steps/s],$s1"
  echo "lock-step 1 vehicle / floor [%],$pct"
  echo "lock-step 8 vehicles [steps/s],$s8"
  echo "lock-step 8 vehicles [vehicle-steps/s],$((s8 * 8))"
  echo "real time 1 vehicle loop latency,$(lat_of "$work/rt1")"
  echo "real time 8 vehicles loop latency,$(lat_of "$work/rt8")"
} > "$out/bench_dds.csv"
echo
echo "| what | value |"
echo "|---|---|"
tail -n +2 "$out/bench_dds.csv" | sed 's/^\([^,]*\),\(.*\)$/| \1 | \2 |/'
echo
echo "bench_dds.sh: table in $out/bench_dds.csv"
