#!/usr/bin/env bash
# The paper scenario in lock-step, distributed over four processes (plus recorder), equals the
# single-process reference run sample for sample, bit for bit (every column of every step); so
# does a vehicle with rotors (deploy/scenarios/rotors.yaml, 10 s), which also converges, and
# one in wind with every surroundings model on (wind.yaml, 16 s: turbulence, the gust at 12 s,
# drag, a force step at 15 s, a sine torque), the wind's columns included; and sensors.yaml
# (20 s at 500 Hz, four vehicles: noisy, delayed 100 Hz positions, attitude and gyro noise, a
# drifting gyro bias; the observer, the finite difference and a velocity sensor as velocity
# sources; one vehicle with rotors, wind, drag, a disturbance and the geometric law as well),
# its CSVs written from run.mcap once the run is over (--csv end).
source "$(dirname "$0")/../lib.sh" "$@"
"$bin/quad_reference" -s "$src/deploy/scenarios/paper.yaml" -o "$work/ref" -l warn
"$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/dist" -D "$domain" \
  --no-figures --timeout 240 > "$work/dist.log" 2>&1 || fail "quad_launch exited $?: $(tail -n 3 "$work/dist.log")"
# A normal run prints no Fast DDS warning on the console and no transport warning in any
# process's log: the shared-memory transport's one start-up warning per participant
# (quad/process/process_log.h) is counted, at debug level, not shown.
! grep -h "warning\] Fast DDS" "$work/dist.log" || fail "Fast DDS warnings on the console (above)"
! grep -h "warning\] Fast DDS RTPS_TRANSPORT" "$work/dist/logs/"*.log ||
  fail "transport warnings in a normal run's logs (above)"
for p in launch plant-0 observer-0 position-0 attitude-0 recorder; do
  [ "$(status "$work/dist" $p fastdds_log.shm_startup_warnings)" -ge 1 ] ||
    fail "$p: the shared-memory transport's start-up warning was not seen (Fast DDS changed?)"
done
n=$(assert_same_csvs "$work/ref" "$work/dist")
rows=$(($(wc -l < "$work/dist/vehicle_0.csv") - 1))
[ "$rows" -eq 40001 ] || fail "expected 40001 samples, got $rows"
grep -q '"mode": "lockstep"' "$work/dist/summary.json" || fail "summary.json mode"
python3 "$src/tests/tools/check_plant_truth.py" "$work/dist/vehicle_0.csv" ||
  fail "the paper's vehicle has rotor or wind columns that are not 0"
pass "$n vehicle, $rows samples: distributed lock-step == reference, bit for bit"
echo "plant: $(status "$work/dist" plant-0 steps) steps, $(status "$work/dist" plant-0 steps_per_s) steps/s"

shortened "$src/deploy/scenarios/rotors.yaml" 10.0 "$work/rotors10.yaml"
n=$(lockstep_vs_reference rotors "$work/rotors10.yaml")
[ "$(status "$work/rotors" plant-0 vehicles.id=0.rotors)" = true ] || fail "the plant flew no rotors"
converged "$work/rotors" 1 0.05
pass "$n vehicle with rotors, 10 s: distributed lock-step == reference, bit for bit; converged"
echo "rotors: $(status "$work/rotors" plant-0 vehicles.id=0.saturated_steps) steps saturated"
python3 "$src/tests/tools/check_plant_truth.py" "$work/rotors/vehicle_0.csv" --rotors 100 700 ||
  fail "the rotors' columns"

shortened "$src/deploy/scenarios/wind.yaml" 16.0 "$work/wind16.yaml"
n=$(lockstep_vs_reference wind "$work/wind16.yaml")
python3 "$src/tests/tools/check_plant_truth.py" "$work/wind/vehicle_0.csv" --rotors 100 700 --wind ||
  fail "the wind's columns"
converged "$work/wind" 1 1.5
pass "$n vehicle in wind, 16 s: distributed lock-step == reference, bit for bit; within 1.5 m"

# Its CSVs written at the end, from run.mcap (--csv end): the same bytes.
n=$(lockstep_vs_reference sensors "$src/deploy/scenarios/sensors.yaml" --csv end)
[ "$n" -eq 4 ] || fail "sensors.yaml: expected 4 vehicles, compared $n"
[ "$(status "$work/sensors" recorder csv)" = end ] || fail "sensors.yaml: the CSVs were not written at the end"
[ "$(status "$work/dist" recorder csv)" = live ] || fail "paper.yaml: the CSVs were not written live"
converged "$work/sensors" 4 0.5
pass "$n vehicles with sensors, every velocity source, every model on, 20 s: distributed lock-step == reference, bit for bit; within 0.5 m"
