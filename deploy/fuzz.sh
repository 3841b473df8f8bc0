#!/usr/bin/env bash
# The libFuzzer targets (tests/fuzz): the scenario and deployment loaders, and each loop
# message as its receiving process handles it, built with clang, AddressSanitizer (leaks
# included) and UndefinedBehaviorSanitizer.
#
#   deploy/fuzz.sh build                 configure and build them in $FUZZ_BUILD_DIR
#   deploy/fuzz.sh run TARGET [SECONDS]  run one for SECONDS (default 30) on its corpus
#                                        tests/fuzz/corpus/TARGET (kept as is: what it finds
#                                        goes to a temporary folder); fails on a crash, a
#                                        leak, an uncaught exception or a 10 s input
#   deploy/fuzz.sh seeds                 rewrite the message targets' seed samples
#   deploy/fuzz.sh list                  the targets
#   deploy/fuzz.sh --help
#
# Environment: FUZZ_BUILD_DIR (default: $BUILD_DIR-fuzz, i.e. build-fuzz), JOBS (default: nproc).
# A failing input is kept as $FUZZ_BUILD_DIR/artifacts/TARGET/crash-* (or leak-, timeout-);
# rerun it with: $FUZZ_BUILD_DIR/bin/fuzz_TARGET FILE. To keep an input as a regression
# case, copy it into tests/fuzz/corpus/TARGET/.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FUZZ_BUILD_DIR:-${BUILD_DIR:-$here/build}-fuzz}
jobs=${JOBS:-$(nproc)}
targets=(scenario deployment measurement estimate setpoint actuator mission)
usage() { sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "fuzz.sh: $*" >&2; exit 2; }

case "${1:-}" in
  build)
    command -v clang++ > /dev/null || die "clang++ not found (deploy/setup.sh installs clang and libclang-rt-14-dev)"
    flags="-g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all"
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQUAD_FUZZ=ON \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" > /dev/null
    echo "fuzz.sh: building the fuzz targets in $build ($jobs job(s))"
    cmake --build "$build" --target fuzz_all -j "$jobs"
    ;;
  run)
    t=${2:-}
    [ -n "$t" ] || die "run: which target? ($(IFS=,; echo "${targets[*]}"))"
    [[ " ${targets[*]} " == *" $t "* ]] || die "run: unknown target '$t' ($(IFS=,; echo "${targets[*]}"))"
    seconds=${3:-30}
    [[ "$seconds" =~ ^[1-9][0-9]*$ ]] || die "run: SECONDS '$seconds' must be a whole number > 0"
    exe=$build/bin/fuzz_$t
    [ -x "$exe" ] || die "run: $exe is not built (deploy/fuzz.sh build)"
    corpus=$here/tests/fuzz/corpus/$t
    [ -d "$corpus" ] && [ -n "$(ls -A "$corpus")" ] || die "run: no corpus in $corpus"
    found=$(mktemp -d "${TMPDIR:-/tmp}/fuzz_$t.XXXXXX")
    artifacts=$build/artifacts/$t
    mkdir -p "$artifacts"
    trap 'rm -rf "$found" "$found.log"' EXIT
    echo "fuzz.sh: fuzz_$t for $seconds s on $(ls "$corpus" | wc -l) corpus input(s)"
    # -timeout: one input may take 10 s at most; -rss_limit_mb: 2 GiB; leaks are errors.
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    set +e
    "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "$found" "$corpus" > "$found.log" 2>&1
    rc=$?
    set -e
    grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)' "$found.log" || true
    if [ "$rc" -ne 0 ]; then
      echo "fuzz.sh: fuzz_$t FAILED (exit $rc); the input is in $artifacts/" >&2
      ls -t "$artifacts" | head -n 3 >&2
      exit 1
    fi
    echo "fuzz.sh: fuzz_$t ok: no crash, leak, uncaught exception or timeout in $seconds s"
    ;;
  seeds)
    [ -x "$build/bin/fuzz_make_seeds" ] || die "seeds: build first (deploy/fuzz.sh build)"
    "$build/bin/fuzz_make_seeds" "$here/tests/fuzz/corpus"
    ;;
  list) printf '%s\n' "${targets[@]}" ;;
  -h|--help) usage ;;
  *) usage >&2; exit 2 ;;
esac
