#!/usr/bin/env bash
# Where a lock-step run's CPU goes: perf samples every process of a run of N vehicles (loop
# alone, 2 s simulated) and prints the share per library and the top functions; then what a
# step costs the kernel and a wake-up costs the machine (deploy/step_counts.py N).
#   deploy/profile_lockstep.sh [N]   (default 32; needs perf: Debian package linux-perf)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
case "${1:-}" in -h|--help) sed -n '2,4p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
n=${1:-32}
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "profile_lockstep.sh: N '$n': a positive whole number" >&2; exit 2; }
command -v perf > /dev/null || { echo "profile_lockstep.sh: perf missing (apt-get install linux-perf)" >&2; exit 2; }
bin=${BUILD_DIR:-$here/build}/bin
[ -x "$bin/quad_launch" ] || { echo "profile_lockstep.sh: build first (deploy/setup.sh)" >&2; exit 2; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
python3 "$here/deploy/fleet_scenario.py" "$n" --duration 2 -o "$work/f.yaml"
perf record -q -F 499 -o "$work/perf.data" -- "$bin/quad_launch" -s "$work/f.yaml" -o "$work/run" \
  -D 104 --no-figures --no-recorder > "$work/launch.log" 2>&1 || { tail "$work/launch.log" >&2; exit 1; }
grep -o 'finished [0-9]* steps in [0-9.]* s ([0-9]* steps/s)' "$work/run/logs/plant-0.log"
grep -o '[a-z]*-0 finished (cpu [0-9.]* s, peak memory [0-9.]* MiB)' "$work/launch.log"
echo "--- CPU samples per library"
perf report -i "$work/perf.data" --sort dso --stdio 2>/dev/null | grep -v '^#' | grep . | head -12
echo "--- top functions"
perf report -i "$work/perf.data" --sort dso,symbol --stdio 2>/dev/null | grep -v '^#' | grep . | head -15 | cut -c1-150
echo "--- per step, and the futex wake-up round trip (deploy/step_counts.py)"
BUILD_DIR=${BUILD_DIR:-$here/build} python3 "$here/deploy/step_counts.py" "$n" --domain 104
