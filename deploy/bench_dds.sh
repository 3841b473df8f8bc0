#!/usr/bin/env bash
# Distributed-system benchmark, all measured in one run on this machine:
#   1. the Fast DDS hop floor: ping-pong between two processes (same QoS, transports and
#      handler model as the services); a lock-step step needs 4 sequential hops = 2 round trips;
#      beside it, the loop time of a ring of four processes placed as the launcher places the
#      roles (deploy/bench_floor.sh), which is what four hops cost here with no work;
#   2. lock-step throughput of the paper scenario (1 vehicle, 10 s, one process per role), with
#      the recorder and without (the loop alone), each pair of runs right after a floor
#      measurement: N pairs, medians of the figures and of the per-pair ratios;
#   3. lock-step throughput of the fleet (8 vehicles, 5 s);
#   4. real-time end-to-end loop latency (measurement sent -> its actuator command in at the
#      plant) at 500 Hz, 1 and 8 vehicles, 20 s each.
# Usage: deploy/bench_dds.sh [--out DIR] [--pairs N]   (defaults out/bench, 5); prints a
# table, writes DIR/bench_dds.csv and DIR/bench_dds_pairs.csv (every pair). Takes about 3
# minutes. Build first (deploy/setup.sh).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$here/out/bench
pairs=5
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --pairs) pairs=${2:?--pairs needs a number}; shift 2
      [[ "$pairs" =~ ^[1-9][0-9]*$ ]] || { echo "bench_dds.sh: --pairs '$pairs': not a positive whole number" >&2; exit 2; } ;;
    *) echo "bench_dds.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
bin=${BUILD_DIR:-$here/build}/bin
for exe in dds_pingpong quad_launch; do
  [ -x "$bin/$exe" ] || { echo "bench_dds.sh: $bin/$exe missing: build first (deploy/setup.sh)" >&2; exit 2; }
done
mkdir -p "$out"
domain=101
source "$here/deploy/shm_cleanup.sh"
work=$(mktemp -d); touch "$work/.started"
trap 'stop_domain $domain "$work/.started"; rm -rf "$work"' EXIT

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/{print $2}') GiB, $(uname -r)"
source "$here/deploy/bench_floor.sh"
launch() {  # launch DIR ARGS...: one run, fails the benchmark with its log when it fails
  local dir=$1; shift
  rm -rf "$dir"  # a run's folder must be new or empty (the pairs reuse theirs)
  "$bin/quad_launch" -o "$dir" -D $domain --no-figures -d 100 "$@" > "$work/launch.log" 2>&1 ||
    { cat "$work/launch.log" >&2; exit 1; }
}
steps_of() { grep -o '([0-9]* steps/s)' "$1/logs/plant-0.log" | tr -dc 0-9; }
lat_of() { grep -o 'loop latency p50 [0-9]* us, p99 [0-9]* us, max [0-9]* us' "$1/logs/plant-0.log" | sed 's/loop latency //'; }
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
sed "s/^duration: .*/duration: 10.0/" "$here/deploy/scenarios/paper.yaml" > "$work/paper10.yaml"
sed "s/^duration: .*/duration: 5.0/" "$here/deploy/scenarios/fleet.yaml" > "$work/fleet5.yaml"
sed "s/^duration: .*/duration: 20.0/" "$here/deploy/scenarios/paper.yaml" > "$work/paper20.yaml"
sed "s/^duration: .*/duration: 20.0/" "$here/deploy/scenarios/fleet.yaml" > "$work/fleet20.yaml"

# 1-2. The floor and one-vehicle lock-step, interleaved: this machine's speed drifts by tens
# of per cent within minutes (shared cores), so each lock-step run is compared with a floor
# measured just before it, and the ratios' median is reported.
echo "[1/4] $pairs x (ping-pong and ring floors, lock-step paper 10 s with the recorder, and without)"
echo "pair,rtt_mean_us,floor_steps_s,lockstep_steps_s,lockstep_pct,loop_alone_steps_s,loop_alone_pct,ring_loop_us,lockstep_pct_ring,loop_alone_pct_ring" > "$out/bench_dds_pairs.csv"
for i in $(seq "$pairs"); do
  rtt=$(floor_pingpong 10000)
  ring=$(floor_ring 10000)
  launch "$work/ls1" -s "$work/paper10.yaml"
  launch "$work/ls1n" -s "$work/paper10.yaml" --no-recorder
  python3 - "$i" "$rtt" "$(steps_of "$work/ls1")" "$(steps_of "$work/ls1n")" "$ring" >> "$out/bench_dds_pairs.csv" <<'PY'
import sys
i, rtt, s, sn, ring = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
floor = 1e6 / (2 * rtt)
print(f"{i},{rtt},{floor:.0f},{s},{100 * s / floor:.1f},{sn},{100 * sn / floor:.1f},{ring},{s * ring * 1e-4:.1f},{sn * ring * 1e-4:.1f}")
PY
  echo "  pair $i: $(tail -1 "$out/bench_dds_pairs.csv")"
done
col() { tail -n +2 "$out/bench_dds_pairs.csv" | cut -d, -f"$1" | tr '\n' ' ' | median; }
rtt=$(col 2); floor=$(col 3); s1=$(col 4); pct=$(col 5); s1n=$(col 6); pctn=$(col 7)
ring=$(col 8); pct_ring=$(col 9); pctn_ring=$(col 10)
echo "[2/4] lock-step, 8 vehicles (fleet, 5 s)"
launch "$work/ls8" -s "$work/fleet5.yaml"
s8=$(steps_of "$work/ls8")
echo "[3/4] real time 500 Hz, 1 vehicle (paper, 20 s)"
launch "$work/rt1" -s "$work/paper20.yaml" -m realtime
echo "[4/4] real time 500 Hz, 8 vehicles (fleet, 20 s)"
launch "$work/rt8" -s "$work/fleet20.yaml" -m realtime
{
  echo "what,value"
  echo "ping-pong mean round trip [us] (median of $pairs),$rtt"
  echo "four-hop floor [steps/s] (median),$floor"
  echo "lock-step 1 vehicle with the recorder [steps/s] (median),$s1"
  echo "lock-step 1 vehicle with the recorder / floor [%] (median of pair ratios),$pct"
  echo "lock-step 1 vehicle loop alone [steps/s] (median),$s1n"
  echo "lock-step 1 vehicle loop alone / floor [%] (median of pair ratios),$pctn"
  echo "four-process ring loop [us] (median; placed as the launcher places the roles),$ring"
  echo "lock-step 1 vehicle with the recorder / ring [%] (median of pair ratios),$pct_ring"
  echo "lock-step 1 vehicle loop alone / ring [%] (median of pair ratios),$pctn_ring"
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
