#!/usr/bin/env bash
# quad_figures: renders the paper's Figures 2-6 as PNG for every vehicle of a recorded run
# (reference or distributed): RUN_DIR/vehicle_<id>.csv -> OUT_DIR/vehicle_<id>_fig{2..6}_*.png;
# and the link figure of a distributed run: RUN_DIR/links.csv -> OUT_DIR/links.png. Or from a
# run's MCAP file alone: its CSVs are made again first (quad_mcap_csv, beside this script).
set -euo pipefail

usage() {
  cat <<USAGE
usage: quad_figures RUN_DIR|RUN.mcap [--out OUT_DIR] [--vehicle ID]

Renders Figs. 2-6 of the paper (3-D trajectory; |dp| and |p~|; d_eta and |d_eps|; theta_hat;
T and |tau|) from each vehicle_<id>.csv in RUN_DIR, with gnuplot; and, when RUN_DIR has the
recorder's links.csv, links.png: each link's median latency and losses over time, the changes
of the faults in force marked (link_figure.py). Given a run's .mcap file instead, it draws
the same from the recording in it (quad_mcap_csv makes the CSVs again, in a temporary folder;
a file whose recorder was killed gives what is whole in it).
  --out OUT_DIR   where the PNG files go (default: RUN_DIR/figures, or figures beside RUN.mcap)
  --vehicle ID    only this vehicle (default: every vehicle_*.csv; then no link figure)
  --version       the version
  -h, --help      this text
USAGE
}

run_dir="" out_dir="" only=""
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --version) echo "quad_figures (@QUAD_FIGURES_VERSION@)"; exit 0 ;;
    --out) [ $# -ge 2 ] || { echo "quad_figures: --out needs a folder" >&2; exit 2; }; out_dir=$2; shift 2 ;;
    --vehicle) [ $# -ge 2 ] || { echo "quad_figures: --vehicle needs an id" >&2; exit 2; }; only=$2; shift 2 ;;
    -*) echo "quad_figures: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [ -z "$run_dir" ] || { echo "quad_figures: one RUN_DIR only" >&2; exit 2; }; run_dir=$1; shift ;;
  esac
done
[ -n "$run_dir" ] || { usage >&2; exit 2; }
here="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)"
if [ -f "$run_dir" ] && [[ "$run_dir" == *.mcap ]]; then
  mcap=$run_dir
  out_dir=${out_dir:-$(dirname "$mcap")/figures}
  run_dir=$(mktemp -d "${TMPDIR:-/tmp}/quad_figures.XXXXXX")
  trap 'rm -rf "$run_dir"' EXIT
  set +e
  "$here/quad_mcap_csv" "$mcap" --out "$run_dir" --log-level warn
  rc=$?
  set -e
  [ $rc = 0 ] || [ $rc = 5 ] || { echo "quad_figures: $mcap: could not be read (quad_mcap_csv exit $rc)" >&2; exit 1; }
fi
[ -d "$run_dir" ] || { echo "quad_figures: $run_dir: no such folder (or not a .mcap file)" >&2; exit 2; }
out_dir=${out_dir:-$run_dir/figures}
mkdir -p "$out_dir"
# figures.gp and link_figure.py: beside this script in a build tree, in
# PREFIX/share/quad-dds/figures once installed.
script=$here/figures.gp
[ -f "$script" ] || script=$here/../share/quad-dds/figures/figures.gp
[ -f "$script" ] || { echo "quad_figures: figures.gp not found beside $here/quad_figures nor in $here/../share/quad-dds/figures" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "quad_figures: gnuplot not found (deploy/setup.sh installs it)" >&2; exit 2; }

shopt -s nullglob
files=("$run_dir"/vehicle_*.csv)
[ ${#files[@]} -gt 0 ] || { echo "quad_figures: $run_dir: no vehicle_*.csv recordings" >&2; exit 2; }
count=0
total=${#files[@]}
[ -z "$only" ] || total=1
for csv in "${files[@]}"; do
  name=$(basename "$csv" .csv)
  id=${name#vehicle_}
  [ -z "$only" ] || [ "$id" = "$only" ] || continue
  # Progress, a line per vehicle (quad_launch shows one every 2 s while it waits).
  echo "quad_figures: [$((count + 1))/$total] vehicle $id: Figures 2-6"
  head -n 1 "$csv" | grep -q '\berr_p_obs\b' || { echo "quad_figures: $csv: not a recording (no err_p_obs column)" >&2; exit 2; }
  [ "$(wc -l < "$csv")" -ge 3 ] || { echo "quad_figures: $csv: fewer than 2 samples" >&2; exit 2; }
  gnuplot -e "csv='$csv'; out='$out_dir/$name'; title_tag='vehicle $id'" "$script"
  count=$((count + 1))
done
[ $count -gt 0 ] || { echo "quad_figures: no recording for vehicle '$only' in $run_dir" >&2; exit 2; }
echo "quad_figures: $((count * 5)) figure(s) for $count vehicle(s) in $out_dir"
# (A links.csv of a header alone, e.g. made from a reference run's MCAP, has nothing to draw.)
if [ -z "$only" ] && [ -f "$run_dir/links.csv" ] && [ "$(wc -l < "$run_dir/links.csv")" -ge 2 ]; then
  python3 "$(dirname "$script")/link_figure.py" "$run_dir" "$out_dir/links.png"
fi
