#!/usr/bin/env bash
# A chaos soak: a real-time fleet of 16 flies DURATION seconds while a seeded schedule kills
# and disturbs it, then a report says whether it came through (deploy/chaos_report.py).
#
#   deploy/chaos.sh [--duration S] [--seed N] [--out DIR] [--domain D] [--every S] [--first S]
#
# Defaults: 600 s, seed 1, out/chaos, domain 90, an event every 20 s from 30 s on (the last
# 20 s before the end or earlier). The run:
# quad_launch -m realtime --respawn 100 --standby (a hot-standby attitude controller), and a
# second monitor (quad_recorder by hand, its own folder). Events, in a seeded order, each
# kind in turn: SIGKILL of the observer, of the position controller, of the primary attitude
# controller (its standby flies on, the launcher restarts it), a link fault set with quadctl
# (20 ms delay and 20 % loss on vehicle k's measurement to its observer) and cleared 3 s
# later, the second monitor killed and started again, two CPU hogs for 5 s. Every 5 s the
# resident memory of each process is sampled. At the end the report checks: after each event
# every vehicle back within 0.1 m of its reference within 15 s; no process left over; each
# process's memory growth (stated; at most 16 MiB); gaps in the recording only at the events;
# no torn line in any CSV; and draws the errors with the events marked (chaos.png). Exit 0
# when the report is clean, 1 when not, 2 on bad arguments or a missing build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${QUAD_BIN:-$here/build/bin}
duration=600 seed=1 out=$here/out/chaos domain=90 every=20 first=30
usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) duration=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --every) every=$2; shift 2 ;;
    --first) first=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "chaos.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for v in duration seed domain every first; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || { echo "chaos.sh: --$v '${!v}': not a whole number" >&2; exit 2; }
done
[ "$duration" -ge 60 ] || { echo "chaos.sh: --duration must be at least 60 s" >&2; exit 2; }
for exe in quad_launch quad_recorder quadctl; do
  [ -x "$bin/$exe" ] || { echo "chaos.sh: $bin/$exe missing: build first (deploy/setup.sh)" >&2; exit 2; }
done
rm -rf "$out"
mkdir -p "$out"
source "$here/deploy/shm_cleanup.sh"
marker=$out/.started
touch "$marker"
events=$out/events.csv mem=$out/memory.csv
echo "t,kind,detail" > "$events"
echo "t,name,pid,rss_kb" > "$mem"
# The fleet: the scenario's 8 vehicles twice, in a 4 x 4 grid (fleet_scenario.py).
python3 "$here/deploy/fleet_scenario.py" 16 --duration "$duration" --control-hz 250 \
  --physics-hz 500 -o "$out/fleet16.yaml"
run_id=chaos$seed
"$bin/quad_launch" -s "$out/fleet16.yaml" -o "$out/run" -D "$domain" -m realtime --run-id "$run_id" \
  --respawn 100 --standby --no-figures --view log --timeout $((duration + 120)) \
  > "$out/launch.log" 2>&1 &
launcher=$!
hogs=()
procs="quad_[a-z]+ .*--domain $domain( |$)"  # the run's processes (not this script)
cleanup() {
  kill "${hogs[@]}" 2>/dev/null || true
  pkill -TERM -f -- "$procs" 2>/dev/null || true
  sleep 0.5
  shm_cleanup "$domain" "$marker"  # what the SIGKILLed processes left in /dev/shm
}
trap cleanup EXIT
t0=$(date +%s.%N)
now() { awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN {printf "%.2f", a - b}'; }
for _ in $(seq 300); do grep -q "loop closed" "$out/run/logs/plant-0.log" 2>/dev/null && break; sleep 0.2; done
grep -q "loop closed" "$out/run/logs/plant-0.log" || { echo "chaos.sh: the fleet never started ($out/launch.log)" >&2; exit 1; }
t0=$(date +%s.%N)  # times from the loop's start (the recording's t, within the start-up)
monitor_n=0
start_monitor() {
  monitor_n=$((monitor_n + 1))
  "$bin/quad_recorder" -s "$out/fleet16.yaml" --domain "$domain" -m realtime --run-id "$run_id" \
    --name "monitor-b" -o "$out/monitor-b-$monitor_n" --view none --udp-only --localhost-only \
    > "$out/monitor-b-$monitor_n.log" 2>&1 &  # UDP only: it is SIGKILLed (docs/operations.md)
  monitor=$!
}
start_monitor
sample_memory() {
  local t; t=$(now)
  for pid in $(pgrep -f -- "$procs"); do
    local name rss
    { name=$(tr '\0' ' ' < /proc/$pid/cmdline | grep -o -- '--name [^ ]*' | cut -d' ' -f2) || true; } 2>/dev/null
    [ -n "$name" ] || name=$({ basename "$(readlink /proc/$pid/exe)"; } 2>/dev/null || echo unknown)
    { rss=$(awk '/VmRSS/ {print $2}' /proc/$pid/status) || continue; } 2>/dev/null
    if [ -n "$rss" ]; then echo "$t,$name,$pid,$rss" >> "$mem"; fi
  done
}
event() { echo "$(now),$1,$2" >> "$events"; echo "chaos.sh: t=$(now) s: $1 $2"; }
kinds=(kill-observer kill-position kill-attitude fault monitor hog)
# The seeded order: a shuffle of the kinds, again and again.
order=$(python3 -c "import random,sys; r=random.Random(int(sys.argv[1])); k=sys.argv[2:]; o=[]
for _ in range(200): s=k[:]; r.shuffle(s); o+=s
print(' '.join(o))" "$seed" "${kinds[@]}")
read -r -a order <<< "$order"
next=$first i=0 last_sample=0
end=$((duration - 20))  # the last event leaves 20 s to settle before the end
while kill -0 $launcher 2>/dev/null; do
  t=$(now); ti=${t%.*}
  if [ $((ti - last_sample)) -ge 5 ]; then sample_memory; last_sample=$ti; fi
  if [ "$ti" -ge "$next" ] && [ "$next" -le "$end" ]; then
    kind=${order[$i]}; i=$((i + 1)); vehicle=$((i % 16))
    case "$kind" in
      kill-observer|kill-position)
        role=${kind#kill-}
        pkill -KILL -f -- "quad_$role .*--domain $domain( |$)" && event "$kind" "SIGKILL $role-0" || true ;;
      kill-attitude)
        pkill -KILL -f -- "quad_attitude .*--name attitude-0 .*--domain $domain( |$)|quad_attitude .*--domain $domain .*--name attitude-0( |$)" &&
          event "$kind" "SIGKILL attitude-0 (the standby flies on)" || true ;;
      fault)
        "$bin/quadctl" -D "$domain" --run-id "$run_id" fault set --topic measurement --reader observer \
          --vehicle $vehicle --delay 20ms --loss 0.2 > /dev/null && event fault "vehicle $vehicle: measurement -> observer 20 ms, 20 % loss, 3 s"
        (sleep 3; "$bin/quadctl" -D "$domain" --run-id "$run_id" fault clear > /dev/null) & ;;
      monitor)
        kill -KILL $monitor 2>/dev/null || true; wait $monitor 2>/dev/null || true
        start_monitor; event monitor "second monitor SIGKILLed and started again" ;;
      hog)
        for _ in 1 2; do timeout 5 sh -c 'while :; do :; done' & hogs+=($!); done
        event hog "two CPU hogs for 5 s" ;;
    esac
    next=$((next + every))
  fi
  sleep 0.2
done
set +e; wait $launcher; rc=$?; set -e
kill -TERM $monitor 2>/dev/null || true; wait $monitor 2>/dev/null || true
sleep 1
left=$(pgrep -af -- "$procs" || true)
echo "chaos.sh: the launcher exited $rc"
python3 "$here/deploy/chaos_report.py" "$out" --launcher-exit "$rc" --left "$left"
