#!/usr/bin/env bash
# Benchmarks, reproducible: builds (Release) and runs them, printing medians.
#   deploy/bench.sh [--out DIR]     (default DIR: out/bench)
# compute floor: the paper scenario (one vehicle, 40 s at 1 kHz) through the reference loop,
# no file output, 5 repetitions (Google Benchmark); plus one step and one RK4 step. Then the
# cost of every model beyond the paper (tests/bench/every_model.yaml) against the paper's, in
# the same run: in the reference loop (medians of 5) and in lock-step over DDS (10 s of
# flight, no recorder, 3 runs of each, alternated; median steps/s of the plant).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$here/out/bench
case "${1:-}" in
  -h|--help) sed -n '2,5p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --out) out=${2:?--out needs a folder} ;;
  "") ;;
  *) echo "bench.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac
build=${BUILD_DIR:-$here/build}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DQUAD_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null
mkdir -p "$out"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/{print $2}') GiB"
"$build/bin/bench_reference" --benchmark_out="$out/bench_reference.json" --benchmark_out_format=json
python3 - "$out/bench_reference.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
med = {b["run_name"].split("/")[0]: b["cpu_time"] for b in runs if b.get("aggregate_name") == "median"}
p, e = med["PaperScenario40s"], med["EveryModel40s"]
print(f"reference loop, 40 s at 1 kHz: paper {p:.1f} ms, every model {e:.1f} ms (median CPU times): "
      f"every model costs {e / p:.2f}x the paper's per step")
PY
# Lock-step over DDS: the same two flights, 10 s each, alternated.
domain=${BENCH_DOMAIN:-97}
work=$(mktemp -d)
trap 'rm -rf "$work"; bash "$here/deploy/shm_cleanup.sh" >/dev/null 2>&1 || true' EXIT
for f in paper:deploy/scenarios/paper.yaml every_model:tests/bench/every_model.yaml; do
  sed "s/^duration: .*/duration: 10.0/" "$here/${f#*:}" > "$work/${f%%:*}.yaml"
done
for i in 1 2 3; do
  for name in paper every_model; do
    "$build/bin/quad_launch" -s "$work/$name.yaml" -o "$work/$name-$i" -D "$domain" --no-recorder \
      --no-figures --view none -l warn --timeout 300 >"$work/$name-$i.log" 2>&1 ||
      { echo "bench.sh: lock-step $name run $i failed (exit $?):" >&2; tail -5 "$work/$name-$i.log" >&2; exit 1; }
    echo "lock-step $name run $i: $(python3 "$here/tests/tools/status.py" "$work/$name-$i/logs/plant-0.status.json" steps_per_s) steps/s"
  done
done | tee "$out/bench_lockstep.txt"
python3 - "$out/bench_lockstep.txt" <<'PY'
import re, statistics, sys
rates = {}
for line in open(sys.argv[1]):
    m = re.match(r"lock-step (\w+) run \d+: ([0-9.e+]+) steps/s", line)
    if m:
        rates.setdefault(m.group(1), []).append(float(m.group(2)))
p, e = statistics.median(rates["paper"]), statistics.median(rates["every_model"])
print(f"lock-step, 10 s at 1 kHz: paper {p:.0f} steps/s, every model {e:.0f} steps/s (medians): "
      f"every model costs {p / e:.2f}x the paper's per step")
PY
echo "bench.sh: results in $out/bench_reference.json, $out/bench_lockstep.txt"
