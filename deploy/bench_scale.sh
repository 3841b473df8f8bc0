#!/usr/bin/env bash
# Scale benchmark: how big a fleet this machine flies, against what Fast DDS itself allows,
# all measured in one run (about 6 minutes):
#   (a) the Fast DDS hop floor: ping-pong between two processes (the services' participant,
#       QoS and handler model), median of 3; a lock-step step needs 4 sequential hops; the
#       targets' floor is 1 / (2 round trips). Beside it, the loop time of a ring of four
#       processes placed on the cores as the launcher places the roles (two of the four hops
#       within a core, which costs less than across: the two-process round trip has both
#       across), median of 3: what a lock-step step of 4 processes costs with no work;
#   (b) lock-step throughput for 1, 8, 32 and 64 vehicles, one process per role serving all
#       of them, the loop alone (no recorder): steps/s, vehicle-steps/s, multiple of real time
#       (dt 1 ms), CPU (all processes, user + system) and peak memory; three runs each, the
#       median reported; each run right after a ping-pong floor measurement of its own, and
#       the median of the three runs' ratios to their own floor beside the ratio to (a)'s;
#   (c) real-time capacity at 250 Hz control and 1 kHz physics: fleets of 8, 16, 32, 64, 128,
#       192, 256, 384, 512 (the most a run takes) for 10 s each; the capacity is the largest
#       fleet up to which every one is within the limits: deadline
#       misses under 0.1 % of the
#       (reader, vehicle, period) slots of the loop's 6 reader links (a DDS deadline miss
#       names a sample set: it counts for every vehicle in it), and the plant's
#       end-to-end loop latency p99 under one control period (4 ms); CPU per vehicle; the p99
#       also of the samples on whose way the machine did not stall (the plant's stall watch),
#       for comparison; the p99's growth per vehicle (least squares over the fleets within
#       the limits); then the largest fleet within the limits again, with the recorder;
#   (d) the reference runner (the same loop in one process, no DDS) on the same work;
#   (e) the cost of DDS Security: the 8-vehicle lock-step and real-time runs, secured; the
#       lock-step run also with make_security.sh --data-protection NONE.
# Usage: deploy/bench_scale.sh [--out DIR] [--quick]   (default out/bench; --quick: only
# 1 and 8 vehicles, for a test). Prints a table; writes DIR/bench_scale.csv and .json.
# Build first (deploy/setup.sh).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$here/out/bench
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,/^set /p' "${BASH_SOURCE[0]}" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --quick) quick=1; shift ;;
    *) echo "bench_scale.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
bin=${BUILD_DIR:-$here/build}/bin
for exe in dds_pingpong quad_launch quad_reference; do
  [ -x "$bin/$exe" ] || { echo "bench_scale.sh: $bin/$exe missing: build first (deploy/setup.sh)" >&2; exit 2; }
done
domain=102
source "$here/deploy/shm_cleanup.sh"
mkdir -p "$out"
work=$(mktemp -d); touch "$work/.started"
trap 'stop_domain $domain "$work/.started"; rm -rf "$work"' EXIT

if [ $quick = 1 ]; then lockstep_fleets="1 8"; realtime_fleets="8"; else
  lockstep_fleets="1 8 32 64"; realtime_fleets="8 16 32 64 128 192 256 384 512"; fi
# Simulated seconds per lock-step run: about the same wall time for each size.
ls_duration() { case $1 in 1) echo 10;; 8) echo 10;; 32) echo 5;; *) echo 3;; esac; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/{print $2}') GiB, $(uname -r)"
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
# launch_tries N DIR ARGS...: one run, tried up to N times; the benchmark fails with the last
# try's log if none succeeds, and says when a run needed more than one.
launch_tries() {
  local tries=$1 dir=$2 try; shift 2
  for try in $(seq "$tries"); do
    rm -rf "$dir"
    if "$bin/quad_launch" -o "$dir" -D $domain --no-figures "$@" > "$work/launch.log" 2>&1; then
      [ "$try" = 1 ] || echo "    (the run's start-up failed $((try - 1)) time(s) before)"
      cp "$work/launch.log" "$dir/launch.log"
      return 0
    fi
    stop_domain $domain "$work/.started"
  done
  grep -v RTPS_ "$work/launch.log" | tail -n 20 >&2; exit 1
}
launch() { launch_tries 1 "$@"; }
# A secured run, tried up to 3 times: Fast DDS 2.9's secure handshake sometimes never
# completes, and the launcher's own 3 start-up attempts can all hit it (seen once in a
# --quick run).
launch_secure() { launch_tries 3 "$@"; }
# Sums over a run's processes, from the launcher's log: CPU seconds and peak memory [MiB].
# (A failed run may have none: 0, not an error that would end the script under pipefail.)
cpu_of() { { grep -o 'finished (cpu [0-9.]* s' "$1/launch.log" || true; } | awk '{s += $3} END {printf "%.2f", s}'; }
mem_of() { { grep -o 'peak memory [0-9.]* MiB' "$1/launch.log" || true; } | awk '{s += $3} END {printf "%.1f", s}'; }
# finished_line DIR: the plant's "finished N steps in W s (S steps/s)" of the run in DIR.
finished_line() { grep -o 'finished [0-9]* steps in [0-9.]* s ([0-9]* steps/s)' "$1/logs/plant-0.log"; }
sps_of() { finished_line "$1" | grep -o '([0-9]*' | tr -d '('; }  # sps_of DIR: its steps/s
# ls_row KIND N SIM_S DIR: the CSV row of the lock-step run of N vehicles in DIR.
ls_row() {
  local kind=$1 n=$2 sim=$3 dir=$4 wall sps cpu
  wall=$(finished_line "$dir" | awk '{print $5}'); sps=$(sps_of "$dir")
  cpu=$(cpu_of "$dir")
  rows+=("$kind,$n,$sim,$wall,$sps,$((sps * n)),$(python3 -c "print(round($sps * 0.001, 2))"),$cpu,$(python3 -c "print(round($cpu / $wall / $n, 4))"),$(mem_of "$dir"),,,,")
}

# (a) The floor.
echo "[a] Fast DDS floors: 3 x (10000 ping-pong round trips, 10000 loops of a four-process ring)"
source "$here/deploy/bench_floor.sh"
rtts="" rings=""
for i in 1 2 3; do rtts+=" $(floor_pingpong)"; rings+=" $(floor_ring)"; done
rtt=$(echo "$rtts" | median)
floor=$(python3 -c "print(round(1e6 / (2 * $rtt)))")
ring_us=$(echo "$rings" | median)

declare -A per_floor_pairs  # vehicles -> median of the runs' vehicle-steps per own floor step
rows=()  # kind,vehicles,sim_s,wall_s,steps_per_s,vehicle_steps_per_s,x_real_time,cpu_s,cpu_cores_per_vehicle,peak_mem_mib,miss_pct,latency_p99_us,ok
# (b) Lock-step, and (d) the reference runner on the same work.
for n in $lockstep_fleets; do
  d=$(ls_duration $n)
  python3 "$here/deploy/fleet_scenario.py" $n --duration $d -o "$work/ls$n.yaml"
  echo "[b] lock-step, $n vehicle(s), $d s simulated"
  # Three runs; the one with the median steps/s is reported (CPU and memory are its own).
  runs=""
  # Each run right after a floor measurement of its own, and the run's ratio to that floor:
  # the median of the three pairs' ratios is the fleet's figure against the floor (this
  # machine's speed drifts by tens of per cent within minutes; bench_dds.sh does the same).
  # One vehicle: its share of the floor [%]; more: vehicle-steps per floor step.
  ratios=""
  for r in 1 2 3; do
    pair_floor=$(python3 -c "print(1e6 / (2 * $(floor_pingpong)))")
    launch "$work/ls$n.$r" -s "$work/ls$n.yaml" --no-recorder
    sps=$(sps_of "$work/ls$n.$r")
    runs+="$sps $r"$'\n'
    if [ "$n" = 1 ]; then ratios+=" $(python3 -c "print(round(100 * $sps / $pair_floor, 1))")"
    else ratios+=" $(python3 -c "print(round($sps * $n / $pair_floor, 2))")"; fi
  done
  if [ "$n" = 1 ]; then pct_pairs=$(echo "$ratios" | median); echo "    per cent of each run's own floor: $(echo $ratios); median $pct_pairs"
  else per_floor_pairs[$n]=$(echo "$ratios" | median); echo "    vehicle-steps per each run's own floor step: $(echo $ratios); median ${per_floor_pairs[$n]}"; fi
  r=$(echo "$runs" | grep . | sort -n | sed -n 2p | awk '{print $2}')
  echo "    steps/s of the 3 runs: $(echo "$runs" | awk '{print $1}' | xargs); median: run $r"
  ls_row lockstep $n $d "$work/ls$n.$r"
  echo "[d] reference runner, $n vehicle(s), $d s simulated"
  # Timed for its speed: a fleet flown for a few seconds may not have converged yet (exit 4).
  "$bin/quad_reference" -s "$work/ls$n.yaml" -o "$work/ref$n" -d 1000 -l warn > /dev/null ||
    [ $? = 4 ]
  rw=$(python3 -c "import json; print(json.load(open('$work/ref$n/summary.json'))['wall_time_s'])")
  rows+=("reference,$n,$d,$rw,$(python3 -c "print(round($d * 1000 / $rw))"),$(python3 -c "print(round($d * 1000 * $n / $rw))"),$(python3 -c "print(round($d / $rw, 1))"),,,,,,,")
done

# (c) Real-time capacity at 250 Hz.
# rt_row KIND N DIR: the CSV row of a 10 s real-time run of N vehicles in DIR; sets $ok.
rt_row() {
  local kind=$1 n=$2 dir=$3 plant p99 calm wall misses slots per_set miss_pct cpu mem
  plant="$dir/logs/plant-0.log"
  p99=$(grep -o 'loop latency p50 [0-9]* us, p99 [0-9]* us' "$plant" | awk '{print $7}')
  # The same, of the samples on whose way no machine stall was noted (the plant's stall watch).
  calm=$(python3 -c "import json,sys; print(round(json.load(open(sys.argv[1]))['loop_latency_outside_stalls']['p99_us']))" "$dir/logs/plant-0.status.json")
  wall=$(grep -o 'finished [0-9]* steps in [0-9.]* s' "$plant" | awk '{print $5}')
  misses=$(grep -ho 'status: deadline_missed=[0-9]*' "$dir"/logs/*.log | cut -d= -f2 | awk '{s += $1} END {print s + 0}')
  # Slots: 6 reader links (measurement at the observer and the attitude controller, actuator
  # at the plant and the observer, estimate, attitude_setpoint) x vehicles x control steps.
  slots=$((6 * n * 2500))
  # A DDS deadline miss names a part of a writer's sample sets: every vehicle in it missed
  # that slot. Every process here serves all n vehicles, so each writer's parts hold as
  # many as the plant's (its status: set_part_vehicles).
  per_set=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['set_part_vehicles'])" "$dir/logs/plant-0.status.json")
  misses=$((misses * per_set))
  miss_pct=$(python3 -c "print(round(100.0 * $misses / $slots, 4))")
  cpu=$(cpu_of "$dir"); mem=$(mem_of "$dir")
  ok=$(python3 -c "print('yes' if $miss_pct < 0.1 and $p99 < 4000 else 'no')")
  rows+=("$kind,$n,10,$wall,250,$((250 * n)),1,$cpu,$(python3 -c "print(round($cpu / $wall / $n, 4))"),$mem,$miss_pct,$p99,$ok,$calm")
  echo "    deadline misses $misses of $slots slots ($miss_pct %), loop latency p99 $p99 us ($calm us outside machine stalls): within the limits: $ok"
}
capacity=0 over=0  # over: a smaller fleet was over the limits
for n in $realtime_fleets; do
  python3 "$here/deploy/fleet_scenario.py" $n --duration 10 --control-hz 250 --physics-hz 1000 -o "$work/rt$n.yaml"
  echo "[c] real time 250 Hz, $n vehicles, 10 s"
  launch "$work/rt$n" -s "$work/rt$n.yaml" -m realtime --no-recorder
  [ -n "${BENCH_KEEP:-}" ] && cp -r "$work/rt$n" "$BENCH_KEEP/"
  rt_row realtime_250hz $n "$work/rt$n"
  if [ "$ok" = yes ] && [ $over = 0 ]; then capacity=$n; else over=1; fi
done
# The largest fleet within the limits again, with the recorder (the main job's setting: every
# role also feeds it, and the recorder shares the two cores).
if [ $capacity -gt 0 ]; then
  echo "[c] real time 250 Hz, $capacity vehicles, 10 s, with the recorder"
  # A run whose recording is incomplete (the recorder could not keep up) is a result here,
  # not a failure of the bench: its row says so (within_limits no, the launcher's exit).
  rc=0
  "$bin/quad_launch" -o "$work/rt${capacity}r" -D $domain --no-figures -s "$work/rt$capacity.yaml" \
    -m realtime --http 0 > "$work/rt${capacity}r.log" 2>&1 || rc=$?
  cp "$work/rt${capacity}r.log" "$work/rt${capacity}r/launch.log"
  [ -f "$work/rt${capacity}r/logs/plant-0.status.json" ] ||
    { grep -v RTPS_ "$work/rt${capacity}r.log" | tail -n 20 >&2; exit 1; }
  rt_row realtime_250hz_recorded $capacity "$work/rt${capacity}r"
  if [ $rc != 0 ]; then
    echo "    the launcher exited $rc: $(grep -c 'dropped$' "$work/rt${capacity}r.log") vehicle(s) with steps missing from the recording"
    IFS=, read -ra f <<< "${rows[-1]}"
    f[12]=no_exit_$rc
    f[7]="" f[8]="" f[9]=""  # CPU and memory: the launcher logs them only for a process that ended well
    rows[-1]=$(IFS=,; echo "${f[*]}")
  fi
fi

# (e) The cost of DDS Security (deploy/security): the 8-vehicle lock-step run and the
# 8-vehicle real-time run again, every participant authenticated, RTPS messages encrypted
# whole and each topic's payload encrypted as well (make_security.sh's default); then the
# lock-step run with the payloads left to the whole-message protection (--data-protection NONE).
"$here/deploy/security/make_security.sh" "$work/sec" > /dev/null
"$here/deploy/security/make_security.sh" "$work/sec_np" --data-protection NONE > /dev/null
secure_ls_row() {  # secure_ls_row KIND SECURITY-DIR: the 8-vehicle lock-step run, secured
  launch_secure "$work/$1" -s "$work/ls8.yaml" --no-recorder --security "$2"
  ls_row "$1" 8 "$(ls_duration 8)" "$work/$1"
}
echo "[e] security: lock-step, 8 vehicles, $(ls_duration 8) s simulated"
secure_ls_row lockstep_secure "$work/sec"
echo "[e] security, payloads left to the whole-message protection: lock-step, 8 vehicles"
secure_ls_row lockstep_secure_payload_none "$work/sec_np"
echo "[e] security: real time 250 Hz, 8 vehicles, 10 s"
launch_secure "$work/rt8s" -s "$work/rt8.yaml" -m realtime --no-recorder --security "$work/sec"
rt_row realtime_250hz_secure 8 "$work/rt8s"

csv="$out/bench_scale.csv"
{
  echo "kind,vehicles,sim_s,wall_s,steps_per_s,vehicle_steps_per_s,x_real_time,cpu_s,cpu_cores_per_vehicle,peak_mem_mib,deadline_miss_pct,loop_latency_p99_us,within_limits,loop_latency_p99_outside_stalls_us"
  printf '%s\n' "${rows[@]}"
} > "$csv"
pairs=""; for n in "${!per_floor_pairs[@]}"; do pairs+="$n=${per_floor_pairs[$n]} "; done
python3 - "$csv" "$out/bench_scale.json" "$rtt" "$floor" "$capacity" "${pct_pairs:-nan}" "$ring_us" "$pairs" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
rtt, floor, capacity = float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
pct_pairs, ring_us = float(sys.argv[6]), float(sys.argv[7])
# vehicles -> the median of its runs' vehicle-steps per own floor step
own = {int(k): float(v) for k, v in (p.split("=") for p in sys.argv[8].split())}
ls = {int(r["vehicles"]): r for r in rows if r["kind"] == "lockstep"}
one = float(ls[1]["steps_per_s"])
res = {"pingpong_round_trip_us": rtt, "four_hop_floor_steps_per_s": floor,
       "lockstep_1_vehicle_pct_of_floor": round(100 * one / floor, 1),
       "lockstep_1_vehicle_pct_of_own_floor_median_of_3": pct_pairs,
       "realtime_250hz_capacity_vehicles": capacity,
       "four_process_ring_loop_us": ring_us,
       "lockstep_1_vehicle_pct_of_ring": round(100 * one * ring_us * 1e-6, 1), "runs": rows}
big = [n for n in ls if n > 1]
for n in big:
    res["lockstep_%d_vehicles_aggregate_x_one" % n] = round(float(ls[n]["vehicle_steps_per_s"]) / one, 2)
for n in ls:
    res["lockstep_%d_vehicle_steps_per_floor_step" % n] = round(float(ls[n]["vehicle_steps_per_s"]) / floor, 2)
    if n in own:
        res["lockstep_%d_vehicle_steps_per_own_floor_step_median_of_3" % n] = own[n]
    res["lockstep_%d_vehicle_steps_per_ring_loop" % n] = round(float(ls[n]["vehicle_steps_per_s"]) * ring_us * 1e-6, 2)
if len(ls) >= 2:
    lo, hi = min(ls), max(ls)
    res["memory_per_vehicle_mib"] = round((float(ls[hi]["peak_mem_mib"]) - float(ls[lo]["peak_mem_mib"])) / (hi - lo), 3)
print()
print("| what | value |")
print("|---|---|")
print("| Fast DDS ping-pong round trip (median of 3) | %.1f us |" % rtt)
print("| four-hop floor 1 / (2 round trips) | %d steps/s |" % floor)
print("| four-process ring, placed as the launcher places the roles (median of 3) | loop %.1f us = %d steps/s |"
      % (ring_us, round(1e6 / ring_us)))
for n in sorted(ls):
    r = ls[n]
    extra = ", %.2f vehicle-steps per floor step (%s%.2f per ring loop)" % (
        res["lockstep_%d_vehicle_steps_per_floor_step" % n],
        "%.2f: median of the 3 runs' ratios to their own floor; " % own[n] if n in own else "",
        res["lockstep_%d_vehicle_steps_per_ring_loop" % n])
    if n > 1:
        extra += ", %.2f x the one-vehicle aggregate" % res["lockstep_%d_vehicles_aggregate_x_one" % n]
    pct = (" (%.1f %% of the floor; %.1f %%: median of the 3 runs' shares of their own floor; %.1f %% of the ring's)"
           % (res["lockstep_1_vehicle_pct_of_floor"], pct_pairs, res["lockstep_1_vehicle_pct_of_ring"])) if n == 1 else ""
    print("| lock-step, %d vehicle(s) | %s steps/s%s = %s vehicle-steps/s (%s x real time)%s; CPU %s s, peak memory %s MiB |"
          % (n, r["steps_per_s"], pct, r["vehicle_steps_per_s"], r["x_real_time"], extra, r["cpu_s"], r["peak_mem_mib"]))
for r in rows:
    if r["kind"] == "reference":
        print("| reference runner, %s vehicle(s), same work | %s vehicle-steps/s (%s x real time) |" % (r["vehicles"], r["vehicle_steps_per_s"], r["x_real_time"]))
for r in rows:
    if r["kind"] in ("realtime_250hz", "realtime_250hz_recorded"):
        print("| real time 250 Hz, %s vehicles%s | deadline misses %s %%, loop latency p99 %s us (%s us outside machine stalls), CPU %s cores per vehicle, peak memory %s MiB: %s |"
              % (r["vehicles"], ", with the recorder" if r["kind"].endswith("recorded") else "",
                 r["deadline_miss_pct"], r["loop_latency_p99_us"], r["loop_latency_p99_outside_stalls_us"],
                 # a failed run's processes log no CPU or memory: "n/a", not a blank
                 r["cpu_cores_per_vehicle"] or "n/a", r["peak_mem_mib"] or "n/a",
                 "within the limits" if r["within_limits"] == "yes" else "over the limits" +
                 ("" if r["within_limits"] == "no" else " (launcher exit %s: recording incomplete)" % r["within_limits"][8:])))
rt = {int(r["vehicles"]): r for r in rows if r["kind"] == "realtime_250hz" and r["within_limits"] == "yes"}
if len(rt) >= 2:
    lo, hi = min(rt), max(rt)
    res["realtime_memory_per_vehicle_mib"] = round(
        (float(rt[hi]["peak_mem_mib"]) - float(rt[lo]["peak_mem_mib"])) / (hi - lo), 3)
    print("| real-time memory per vehicle beyond the fixed cost (%d vs %d, within the limits) | %.2f MiB |"
          % (hi, lo, res["realtime_memory_per_vehicle_mib"]))
if len(rt) >= 2:
    # The loop latency p99's growth with the fleet: the least-squares slope over the fleets
    # within the limits.
    xs = sorted(rt)
    ys = [float(rt[n]["loop_latency_p99_us"]) for n in xs]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    res["realtime_latency_p99_growth_us_per_vehicle"] = round(slope, 2)
    print("| real-time loop latency p99 growth (least squares, %d to %d vehicles, within the limits) | %.2f us per vehicle |"
          % (xs[0], xs[-1], slope))
print("| real-time capacity at 250 Hz | %d vehicles |" % capacity)
sec = {r["kind"]: r for r in rows if r["kind"].endswith("_secure")}
plain_rt = [r for r in rows if r["kind"] == "realtime_250hz" and r["vehicles"] == "8"]
if "lockstep_secure" in sec and 8 in ls:
    a, b = ls[8], sec["lockstep_secure"]
    res["security_lockstep_8_throughput_ratio"] = round(float(b["steps_per_s"]) / float(a["steps_per_s"]), 3)
    print("| security, lock-step 8 vehicles | %s steps/s (%.0f %% of the open run's), CPU %s s (open: %s s) |"
          % (b["steps_per_s"], 100 * float(b["steps_per_s"]) / float(a["steps_per_s"]), b["cpu_s"], a["cpu_s"]))
np = [r for r in rows if r["kind"] == "lockstep_secure_payload_none"]
if np and 8 in ls:
    a, b = ls[8], np[0]
    res["security_payload_none_lockstep_8_throughput_ratio"] = round(float(b["steps_per_s"]) / float(a["steps_per_s"]), 3)
    print("| security with --data-protection NONE, lock-step 8 vehicles | %s steps/s (%.0f %% of the open run's), CPU %s s |"
          % (b["steps_per_s"], 100 * float(b["steps_per_s"]) / float(a["steps_per_s"]), b["cpu_s"]))
if "realtime_250hz_secure" in sec and plain_rt:
    a, b = plain_rt[0], sec["realtime_250hz_secure"]
    print("| security, real time 250 Hz 8 vehicles | loop latency p99 %s us (open: %s us), %s cores per vehicle (open: %s), misses %s %% |"
          % (b["loop_latency_p99_us"], a["loop_latency_p99_us"], b["cpu_cores_per_vehicle"], a["cpu_cores_per_vehicle"], b["deadline_miss_pct"]))
json.dump(res, open(sys.argv[2], "w"), indent=1)
if "memory_per_vehicle_mib" in res:
    print("| memory per vehicle beyond the fixed cost (lock-step, %d vs %d) | %.2f MiB |" % (max(ls), min(ls), res["memory_per_vehicle_mib"]))
PY
echo
echo "bench_scale.sh: $csv, $out/bench_scale.json"
