#!/usr/bin/env bash
# Sets up a Debian 12 machine for the project, builds it, and optionally runs the main job or
# the test suite. Idempotent: when every package is present it only (re)builds.
#
#   deploy/setup.sh            install the packages to build and fly (as root) and build
#                              (with the tests if every test package is there)
#   deploy/setup.sh run [DIR]  ... then run the main job into DIR (default out/fleet): the
#                              8-vehicle fleet over Fast DDS in lock-step (one process per
#                              role, and the recorder), with its figures; no test package
#   deploy/setup.sh test       install the test packages too, build with the tests and the
#                              fuzz targets (deploy/fuzz.sh), fetch tests/node's npm packages
#                              (its lock file) and run the whole test suite (ctest -j2)
#   deploy/setup.sh --help
#
# Environment: BUILD_DIR (default: build), BUILD_TYPE (default: Release), JOBS (default: nproc),
# HTTP_PORT (run: the live dashboard's port, default 8080; 0: none).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build}
build_type=${BUILD_TYPE:-Release}
jobs=${JOBS:-$(nproc)}

usage() { sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

action=build
case "${1:-}" in
  "" ) ;;
  run|test) action=$1; shift ;;
  -h|--help) usage; exit 0 ;;
  *) echo "setup.sh: unknown argument '$1' (expected: run, test or --help)" >&2; exit 2 ;;
esac

# Debian packages to build and fly: build tools, libraries (Boost for its normal distribution
# only, header-only; zstd, lz4 and zlib for the MCAP recordings), the code generator, plotting,
# the dashboard's server, chart library and write token (OpenSSL), the Foxglove WebSocket
# server's library (websocketpp over standalone Asio), ssh for quad_launch
# --all, openssl for deploy/security, procps (pgrep, pkill) for the sweeps, file (cpack's Debian package: it
# finds the programs whose libraries dpkg-shlibdeps turns into Depends).
packages=(
  build-essential cmake pkg-config git python3 file
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libboost-dev libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev libzstd-dev liblz4-dev zlib1g-dev libssl-dev
  gnuplot-nox libcpp-httplib-dev libjs-chart.js libwebsocketpp-dev libasio-dev
  openssh-client openssl procps
)
# ... and for the tests only (`test`): Google Test and Benchmark, a browser and its protocol's
# client (the dashboard tests), network namespaces (iproute2: the multi-host tests), strace
# (what a process sends: test_one_copy), clang and
# its libFuzzer runtime (deploy/fuzz.sh), Eclipse Cyclone DDS and its idlc (the
# interoperability test), Node.js and npm (the MCAP readers of tests/node, from its lock file),
# debootstrap (the Debian package's test installs it into a pristine Debian 12 root).
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium python3-websocket iproute2 strace
  clang libclang-rt-14-dev
  cyclonedds-dev cyclonedds-tools debootstrap
)
if [ "$action" = test ]; then
  packages+=("${test_packages[@]}")
  # Node.js from any source will do (this machine may have one that is not Debian's).
  command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${#missing[@]} package(s): ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: installing packages needs root; run it as root or with sudo" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#packages[@]} packages present"
fi

# `test` builds the tests; `run` and a plain build do too when every test package is there (a
# developer's machine), and leave them out otherwise: a machine set up to fly, or one with
# some of them only (libgtest-dev alone would configure, then fail on Cyclone DDS).
tests=OFF
if [ "$action" = test ]; then
  tests=ON
else
  absent=()
  for p in "${test_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || absent+=("$p")
  done
  if [ ${#absent[@]} -eq 0 ]; then
    tests=ON
  elif [ ${#absent[@]} -lt ${#test_packages[@]} ]; then
    echo "setup.sh: building without the tests: ${#absent[@]} of the test packages missing" \
         "(${absent[*]}); './deploy/setup.sh test' installs them"
  fi
fi
echo "setup.sh: configuring ($build_type, tests $tests) in $build_dir"
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" -DQUAD_WERROR=ON \
  -DQUAD_BUILD_TESTS="$tests" >/dev/null
echo "setup.sh: building with $jobs job(s)"
cmake --build "$build_dir" -j "$jobs"

case "$action" in
  run)
    out=${1:-$here/out/fleet}
    http=${HTTP_PORT:-8080}
    [[ "$http" =~ ^[0-9]+$ ]] || { echo "setup.sh: HTTP_PORT '$http': not a port number" >&2; exit 2; }
    [ "$http" = 0 ] || echo "setup.sh: the live dashboard is on http://localhost:$http/ while the fleet flies"
    # --force: the main job replaces its own folder's earlier run (never one in use).
    "$build_dir/bin/quad_launch" --scenario "$here/deploy/scenarios/fleet.yaml" --out "$out" \
      --force --decimate 10 --http "$http"
    echo "setup.sh: recording (vehicle_<id>.csv, run.mcap, links.csv, summary.json), figures/ and logs/ in $out"
    ;;
  test)
    # The fuzz targets build apart, with clang and sanitizers; the suite runs them from there.
    FUZZ_BUILD_DIR="$build_dir-fuzz" JOBS="$jobs" "$here/deploy/fuzz.sh" build
    # The ecosystem's own MCAP readers, as the lock file pins them.
    echo "setup.sh: installing the test tools of tests/node (npm ci)"
    npm ci --prefix "$here/tests/node" --no-audit --no-fund --ignore-scripts --loglevel=error
    cd "$build_dir"
    ctest -j2 --output-on-failure --timeout 600
    ;;
esac
