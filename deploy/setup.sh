#!/usr/bin/env bash
# Sets up a Debian 12 machine for the project, builds it, and optionally runs the main job or
# the test suite. Idempotent: when every package is present it only (re)builds.
#
#   deploy/setup.sh            install the packages (as root) and build
#   deploy/setup.sh run [DIR]  ... then run the main job into DIR (default out/fleet): the
#                              8-vehicle fleet over Fast DDS in lock-step (one process per
#                              role, and the recorder), with its figures
#   deploy/setup.sh test       ... then build the fuzz targets (deploy/fuzz.sh) and run the
#                              whole test suite (ctest -j2)
#   deploy/setup.sh --help
#
# Environment: BUILD_DIR (default: build), BUILD_TYPE (default: Release), JOBS (default: nproc),
# HTTP_PORT (run: the live dashboard's port, default 8080; 0: none).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build}
build_type=${BUILD_TYPE:-Release}
jobs=${JOBS:-$(nproc)}

usage() { sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

action=build
case "${1:-}" in
  "" ) ;;
  run|test) action=$1; shift ;;
  -h|--help) usage; exit 0 ;;
  *) echo "setup.sh: unknown argument '$1' (expected: run, test or --help)" >&2; exit 2 ;;
esac

# Debian packages the project needs: build tools, libraries, code generator, plotting, browser,
# network namespaces for the multi-host tests (iproute2), ssh for quad_launch --all, openssl
# for deploy/security, procps (pgrep, pkill) for the tests, clang and its libFuzzer runtime for
# the fuzz targets (deploy/fuzz.sh), Eclipse Cyclone DDS and its idlc for the interoperability
# test (a reader of another DDS implementation).
packages=(
  build-essential cmake pkg-config git python3
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libspdlog-dev libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  libcpp-httplib-dev libjs-chart.js
  chromium python3-websocket
  iproute2 openssh-client openssl procps
  clang libclang-rt-14-dev
  cyclonedds-dev cyclonedds-tools
)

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

echo "setup.sh: configuring ($build_type) in $build_dir"
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" -DQUAD_WERROR=ON >/dev/null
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
    echo "setup.sh: recording (vehicle_<id>.csv, summary.json), figures/ and logs/ in $out"
    ;;
  test)
    # The fuzz targets build apart, with clang and sanitizers; the suite runs them from there.
    FUZZ_BUILD_DIR="$build_dir-fuzz" JOBS="$jobs" "$here/deploy/fuzz.sh" build
    cd "$build_dir"
    ctest -j2 --output-on-failure --timeout 600
    ;;
esac
