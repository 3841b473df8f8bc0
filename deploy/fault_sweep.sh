#!/usr/bin/env bash
# The measured delay and loss margin of each link of the loop: flies the paper scenario (or
# --scenario, one vehicle) in real time over a grid of injected latency and loss on one link
# at a time, and tabulates the tracking error after the transient (RMS of |p_d - p| over
# t >= 5 s), the worst error, the failsafe entries and whether the flight diverged.
#   links: the loop's six: measurement->observer, measurement->attitude,
#          estimate->position, attitude_setpoint->attitude, actuator->plant,
#          actuator->observer (the fault at that reader only: quad/link_fault.h)
#   latency: fixed delays; loss: independent, and bursty (Gilbert-Elliott, mean burst 5
#          samples) at the same mean
# Usage: deploy/fault_sweep.sh [--out DIR] [--duration S] [--delays "0 0.01 ..."]
#        [--losses "0.1 0.3 ..."] [--links "measurement:observer ..."] [--domain N]
#        [--scenario FILE] (default deploy/scenarios/paper.yaml; its vehicle 0 is judged)
#        [--plot-only]   (redraws DIR/sweep.png from DIR/sweep.csv, no flights)
# Defaults: out/sweep, 12 s flights, delays 0 5 10 20 50 100 ms, losses 10 30 50 %, the six
# links: 6 x (6 + 2 x 3) = 72 flights, about 22 minutes. Writes DIR/sweep.csv and
# DIR/sweep.png and prints the table. Build first (deploy/setup.sh).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$here/out/sweep
duration=12
delays="0 0.005 0.01 0.02 0.05 0.1"
losses="0.1 0.3 0.5"
links="measurement:observer measurement:attitude estimate:position attitude_setpoint:attitude actuator:plant actuator:observer"
domain=103
plot_only=0
scenario=$here/deploy/scenarios/paper.yaml
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --scenario) scenario=${2:?--scenario needs a file}; shift 2
      [ -r "$scenario" ] || { echo "fault_sweep.sh: --scenario '$scenario': no such readable file" >&2; exit 2; } ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --duration) duration=${2:?--duration needs seconds}; shift 2 ;;
    --delays) delays=${2?--delays needs a list}; shift 2 ;;
    --losses) losses=${2?--losses needs a list}; shift 2 ;;
    --links) links=${2:?--links needs a list}; shift 2 ;;
    --plot-only) plot_only=1; shift ;;
    --domain) domain=${2:?--domain needs a number}; shift 2
      [[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || { echo "fault_sweep.sh: --domain '$domain': 0 to 232" >&2; exit 2; } ;;
    *) echo "fault_sweep.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
python3 -c "import sys; d = float(sys.argv[1]); sys.exit(0 if 6 <= d <= 600 else 1)" "$duration" 2>/dev/null ||
  { echo "fault_sweep.sh: --duration '$duration': seconds in [6, 600] (the error is taken from t = 5 s)" >&2; exit 2; }
for x in $delays $losses; do
  python3 -c "import sys; float(sys.argv[1])" "$x" 2>/dev/null || { echo "fault_sweep.sh: '$x' is not a number" >&2; exit 2; }
done
bin=${BUILD_DIR:-$here/build}/bin
[ -x "$bin/quad_launch" ] || { echo "fault_sweep.sh: $bin/quad_launch missing: build first (deploy/setup.sh)" >&2; exit 2; }
command -v gnuplot > /dev/null || { echo "fault_sweep.sh: gnuplot missing (deploy/setup.sh installs it)" >&2; exit 2; }
mkdir -p "$out"
# On exit: stop this sweep's flight processes (stop_domain spares this script, whose own
# arguments name the domain too), remove the shared-memory files they left and the work folder.
source "$here/deploy/shm_cleanup.sh"
work=$(mktemp -d); touch "$work/.started"
trap 'stop_domain $domain "$work/.started"; rm -rf "$work"' EXIT
base="$work/base.yaml"
sed "s/^duration: .*/duration: $duration/" "$scenario" > "$base"
csv="$out/sweep.csv"
if [ $plot_only = 1 ]; then
  [ -s "$csv" ] || { echo "fault_sweep.sh: --plot-only: no $csv" >&2; exit 2; }
else
echo "link,kind,delay_s,loss,rms_err_p_after_5s_m,max_err_p_after_5s_m,failsafe_entries,diverged,exit,machine_stalls" > "$csv"
runs=()
for l in $links; do
  for d in $delays; do runs+=("$l delay $d 0"); done
  for p in $losses; do runs+=("$l independent 0 $p" "$l bursty 0 $p"); done
done
echo "fault sweep: ${#runs[@]} real-time flights of $duration s ($(basename "$scenario")), into $out"
i=0
for r in "${runs[@]}"; do
  read -r link kind delay loss <<< "$r"
  i=$((i + 1))
  topic=${link%%:*} reader=${link##*:}
  scen="$work/run.yaml"
  cp "$base" "$scen"
  case "$kind" in
    delay) [ "$delay" = 0 ] || printf 'faults:\n  - {topic: %s, reader: %s, delay: %s}\n' "$topic" "$reader" "$delay" >> "$scen" ;;
    independent) printf 'faults:\n  - {topic: %s, reader: %s, loss: %s}\n' "$topic" "$reader" "$loss" >> "$scen" ;;
    bursty)  # exit 0.2 (bursts of 5 on average); enter so that the mean loss is `loss`
      enter=$(python3 -c "import sys; p = float(sys.argv[1]); print(0.2 * p / (1 - p))" "$loss")
      printf 'faults:\n  - {topic: %s, reader: %s, burst: {enter: %s, exit: 0.2}}\n' "$topic" "$reader" "$enter" >> "$scen" ;;
  esac
  rm -rf "$work/run"
  set +e
  "$bin/quad_launch" -s "$scen" -o "$work/run" -D $domain -m realtime --no-figures --view none \
    --timeout $((${duration%.*} + 60)) > "$work/launch.log" 2>&1
  rc=$?
  set -e
  python3 - "$work/run" "$link" "$kind" "$delay" "$loss" "$rc" >> "$csv" <<'PY'
import csv, math, re, sys
run, link, kind, delay, loss, rc = sys.argv[1:7]
errs = []
try:
    for row in csv.DictReader(open(run + "/vehicle_0.csv")):
        if float(row["t"]) >= 5.0:
            errs.append(float(row["err_p"]))
except (OSError, KeyError, ValueError):
    pass
fin = [e for e in errs if math.isfinite(e)]
rms = math.sqrt(sum(e * e for e in fin) / len(fin)) if fin else float("nan")
worst = max(fin) if fin else float("nan")
try:
    fs = int(re.search(r"failsafe_entries=(\d+)", open(run + "/logs/plant-0.log").read()).group(1))
except (OSError, AttributeError):
    fs = -1
diverged = int(not fin or len(fin) < len(errs) or worst > 1.0)
# The machine's stalls during the flight, as its processes saw them (stall_watch.h): a flight
# that failed through one says more about the machine than about the loop.
import glob, json
stalls = 0
for status in glob.glob(run + "/logs/*.status.json"):
    try:
        stalls = max(stalls, int(json.load(open(status)).get("machine_stalls") or 0))
    except (OSError, ValueError, TypeError):
        pass
print("%s,%s,%s,%s,%.6g,%.6g,%d,%d,%s,%d" % (link.replace(":", "->"), kind, delay, loss, rms, worst, fs, diverged, rc, stalls))
PY
  echo "[$i/${#runs[@]}] $(tail -n 1 "$csv")"
  # A flight that went into the failsafe or diverged keeps its logs, to tell why.
  if tail -n 1 "$csv" | awk -F, '{exit !($7 != 0 || $8 != 0)}'; then
    cp -r "$work/run/logs" "$out/flight_${i}_logs" 2>/dev/null || true
  fi
done
fi
# Plot: RMS error against delay (left) and against mean loss (right), one line per link.
python3 - "$csv" "$work" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
links = sorted(set(r["link"] for r in rows), key=[r["link"] for r in rows].index)
rows = [r for r in rows if r["diverged"] != "1"]  # as the titles say: no point for those
for i, l in enumerate(links):
    with open("%s/delay_%d.dat" % (sys.argv[2], i), "w") as f:
        for r in rows:
            if r["link"] == l and r["kind"] == "delay":
                f.write("%g %s\n" % (1e3 * float(r["delay_s"]), r["rms_err_p_after_5s_m"]))
    for kind in ("independent", "bursty"):
        with open("%s/%s_%d.dat" % (sys.argv[2], kind, i), "w") as f:
            for r in rows:
                if r["link"] == l and r["kind"] == kind:
                    f.write("%g %s\n" % (100 * float(r["loss"]), r["rms_err_p_after_5s_m"]))
with open(sys.argv[2] + "/links.txt", "w") as f:
    f.write("\n".join(links))
# Points per panel: a panel whose flights all diverged gets a note instead of its lines.
with open(sys.argv[2] + "/points.txt", "w") as f:
    f.write("%d %d\n" % (sum(r["kind"] == "delay" for r in rows),
                         sum(r["kind"] != "delay" for r in rows)))
PY
n=$(wc -l < "$work/links.txt"); n=$((n + 1))
read -r delay_points loss_points < "$work/points.txt"
# An empty panel (gnuplot refuses a plot with no point at all): the note, on fixed ranges.
empty_panel() {
  echo "set label 1 'every flight of this panel diverged' at graph 0.5,0.5 center"
  echo "unset logscale y; set xrange [0:1]; set yrange [0:1]; plot NaN notitle"
  echo "unset label 1; set autoscale; set logscale y"
}
# The loss panel only when the grid has losses (--losses "" sweeps the delays alone).
losses_swept=$(awk -F, 'NR > 1 && $2 != "delay"' "$csv" | wc -l)
{
  if [ "$losses_swept" -gt 0 ]; then
    echo "set terminal pngcairo noenhanced size 1400,560 font 'sans,10'"
  else
    echo "set terminal pngcairo noenhanced size 700,560 font 'sans,10'"
  fi
  echo "set output '$out/sweep.png'"
  echo "set multiplot layout 1,$([ "$losses_swept" -gt 0 ] && echo 2 || echo 1)"
  echo "set logscale y; set grid; set key top left; set ylabel 'RMS |p_d - p| after 5 s [m]'"
  echo "set title 'injected latency (one link at a time; a diverged flight has no point, in either panel)'; set xlabel 'delay [ms]'"
  if [ "$delay_points" = 0 ]; then empty_panel; else
    printf "plot "
    for ((i = 0; i < n; i++)); do
      printf "'%s/delay_%d.dat' w lp title '%s'%s" "$work" $i "$(sed -n "$((i + 1))p" "$work/links.txt")" "$([ $i -lt $((n - 1)) ] && echo ', ')"
    done
    echo
  fi
  if [ "$losses_swept" -gt 0 ]; then
    echo "set title 'injected loss: independent (solid), bursty with mean burst 5 (dashed)'; set xlabel 'mean loss [%]'"
    if [ "$loss_points" = 0 ]; then empty_panel; else
      printf "plot "
      for ((i = 0; i < n; i++)); do
        printf "'%s/independent_%d.dat' w lp lc %d dt 1 title '%s', '%s/bursty_%d.dat' w lp lc %d dt 2 notitle%s" \
          "$work" $i $((i + 1)) "$(sed -n "$((i + 1))p" "$work/links.txt")" "$work" $i $((i + 1)) "$([ $i -lt $((n - 1)) ] && echo ', ')"
      done
      echo
    fi
  fi
  echo "unset multiplot"
} > "$work/plot.gp"
gnuplot "$work/plot.gp" || { echo "fault_sweep.sh: gnuplot failed" >&2; exit 1; }
# The table, aligned (awk: no tool beyond what every Debian has).
awk -F, '{ for (i = 1; i <= NF; i++) { cell[NR, i] = $i; if (length($i) > w[i]) w[i] = length($i) }
           if (NF > cols) cols = NF }
         END { for (r = 1; r <= NR; r++) { line = ""
                 for (i = 1; i <= cols; i++) line = line sprintf("%-" w[i] "s", cell[r, i]) (i < cols ? "  " : "")
                 print line } }' "$csv"
echo "wrote $csv and $out/sweep.png"
