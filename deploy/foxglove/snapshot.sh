#!/usr/bin/env bash
# A still of the 3D scene a run gives Foxglove's 3D panel, drawn headless (Foxglove itself does
# not run here): the run's /scene/entities and /scene/transforms at one moment, placed as the
# panel places them (tests/node/scene_points.mjs), drawn by gnuplot: the whole fleet with its
# reference lines, and vehicle 0 close up at its true size (arms and rotor discs).
#
#   deploy/foxglove/snapshot.sh [--mcap RUN.mcap] [--at SECONDS] [-o PNG]
#
# Without --mcap it flies deploy/scenarios/fleet.yaml for 12 s in lock-step first (about
# 20 s). Defaults: --at 9, -o monitor/figures/foxglove_scene.png. Needs a build and
# tests/node's packages (deploy/setup.sh test).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
mcap="" at=9 out="$here/monitor/figures/foxglove_scene.png"
while [ $# -gt 0 ]; do
  case $1 in
    --mcap) mcap=$2; shift 2 ;;
    --at) at=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "snapshot.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -d "$here/tests/node/node_modules/@mcap/core" ] ||
  { echo "snapshot.sh: tests/node has no node_modules (deploy/setup.sh test runs npm ci)" >&2; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/quad_snapshot.XXXXXX")
trap 'rm -rf "$work"' EXIT
if [ -z "$mcap" ]; then
  echo "snapshot.sh: flying deploy/scenarios/fleet.yaml for 12 s (lock-step)"
  sed 's/^duration: .*/duration: 12.0/' "$here/deploy/scenarios/fleet.yaml" > "$work/fleet.yaml"
  "$here/build/bin/quad_launch" -s "$work/fleet.yaml" -o "$work/run" -D 93 --no-figures \
    --view none --timeout 120 > "$work/launch.log" 2>&1 ||
    { echo "snapshot.sh: the flight failed:" >&2; tail -5 "$work/launch.log" >&2; exit 1; }
  mcap=$work/run/run.mcap
fi
[ -f "$mcap" ] || { echo "snapshot.sh: $mcap: no such file" >&2; exit 1; }
node "$here/tests/node/scene_points.mjs" "$mcap" --at "$at" --out "$work/scene.dat" > /dev/null
# Vehicle 0's centre, for the close-up: the mean of its hub, arms and rotors (its entity is
# the first drawn: the first 7 segments of the first non-empty vehicle block).
read -r cx cy cz < <(node -e '
  const fs = require("fs");
  const blocks = fs.readFileSync(process.argv[1], "utf8").split("\n\n\n").slice(1, 4);
  for (const b of blocks) {
    const segs = b.trim().split("\nNaN NaN NaN\n");
    if (segs[0].startsWith("NaN")) continue;
    const pts = segs.slice(0, 7).flatMap((s) => s.split("\n").map((l) => l.split(" ").map(Number)));
    const mean = [0, 1, 2].map((i) => pts.reduce((a, p) => a + p[i], 0) / pts.length);
    console.log(mean.join(" "));
    process.exit(0);
  }
  process.exit(1);' "$work/scene.dat")
mkdir -p "$(dirname "$out")"
gnuplot <<GP
set terminal pngcairo size 1200,560 enhanced font 'DejaVu Sans,11'
set output '$out'
set multiplot layout 1,2 title "The 3D scene of run.mcap at t = $at s (/scene/entities, /scene/transforms), drawn headless\n"
set xyplane at 0
set view 55, 35
set xlabel 'x [m]'; set ylabel 'y [m]'; set zlabel 'z [m]' rotate
set key top left
set title 'the fleet and its references'
splot '$work/scene.dat' index 0 with lines lc rgb '#999999' title 'reference', \
      '' index 1 with lines lw 2 lc rgb '#1f78e6' title 'flying', \
      '' index 2 with lines lw 2 lc rgb '#ff9e00' title 'failsafe', \
      '' index 3 with lines lw 2 lc rgb '#d91a1a' title 'crashed'
set title 'vehicle 0, true size'
set xrange [$cx-0.3:$cx+0.3]; set yrange [$cy-0.3:$cy+0.3]; set zrange [$cz-0.15:$cz+0.15]
set xyplane relative 0
set view 60, 30, 1, 1
set view equal xyz
set xtics 0.1; set ytics 0.1; set ztics 0.1
splot '$work/scene.dat' index 0 with lines lc rgb '#999999' notitle, \
      '' index 1 with lines lw 2 lc rgb '#1f78e6' notitle, \
      '' index 2 with lines lw 2 lc rgb '#ff9e00' notitle, \
      '' index 3 with lines lw 2 lc rgb '#d91a1a' notitle
unset multiplot
GP
echo "snapshot.sh: wrote $out"
