#!/usr/bin/env bash
# Step-size study of the paper scenario: runs the reference at several dt and prints the final
# and RMS tracking error, and whether the loop stayed stable. Reproduces the table of docs/math.md, "Step size".
#   deploy/step_size_study.sh [dt ...]     (default: 0.0001 0.0005 0.001 0.002 0.005 0.007)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
case "${1:-}" in -h|--help) sed -n '2,4p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
bin=${BUILD_DIR:-$here/build}/bin
[ -x "$bin/quad_reference" ] || { echo "step_size_study.sh: build first (deploy/setup.sh)" >&2; exit 2; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
dts=("$@"); [ ${#dts[@]} -gt 0 ] || dts=(0.0001 0.0005 0.001 0.002 0.005 0.007)
printf '| dt [s] | final ‖Δp‖ [m] | final ‖p̃‖ [m] | RMS ‖Δp‖ over 40 s [m] | stable |\n|---|---|---|---|---|\n'
for dt in "${dts[@]}"; do
  sed "s/^dt: 0.001 /dt: $dt /" "$here/deploy/scenarios/paper.yaml" > "$work/p.yaml"
  # quad_reference: 0 converged, 4 flown but not within converge_within, 1 diverged.
  rc=0; "$bin/quad_reference" -s "$work/p.yaml" -o "$work/r" -d 1000000 -l off --force || rc=$?
  if [ "$rc" = 0 ] || [ "$rc" = 4 ]; then
    python3 - "$work/r/summary.json" "$dt" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))["vehicles"][0]
print("| %s | %.2e | %.2e | %.4f | yes |" % (sys.argv[2], v["err_p"]["final"], v["err_p_obs"]["final"], v["err_p"]["rms"]))
PY
  else
    echo "| $dt | - | - | - | no (diverged) |"
  fi
  rm -rf "$work/r"
done
