#!/usr/bin/env bash
# Benchmarks, reproducible: builds (Release) and runs them, printing medians.
#   deploy/bench.sh [--out DIR]     (default DIR: out/bench)
# compute floor: the paper scenario (one vehicle, 40 s at 1 kHz) through the reference loop,
# no file output, 5 repetitions (Google Benchmark); plus one step and one RK4 step.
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
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" --target bench_reference >/dev/null
mkdir -p "$out"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/{print $2}') GiB"
"$build/bin/bench_reference" --benchmark_out="$out/bench_reference.json" --benchmark_out_format=json
echo "bench.sh: results in $out/bench_reference.json"
