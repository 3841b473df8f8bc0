#!/usr/bin/env bash
# A bad scenario makes every process exit non-zero (2) with one message naming file, line, key
# and reason, before it joins the domain; so do a bad --vehicles list, a missing QoS file and
# bad deployment files.
source "$(dirname "$0")/../lib.sh" "$@"
sed 's/k_eps: 2/k_eps: -2/' "$src/deploy/scenarios/paper.yaml" > "$work/bad.yaml"
check() {  # check WHAT PATTERN COMMAND...
  local what=$1 pattern=$2; shift 2
  set +e; "$@" > "$work/out.txt" 2>&1; local rc=$?; set -e
  [ $rc -eq $EXIT_BAD_INPUT ] || { cat "$work/out.txt" >&2; fail "$what: exit status $rc (expected 2)"; }
  grep -qE -- "$pattern" "$work/out.txt" || { cat "$work/out.txt" >&2; fail "$what: no '$pattern'"; }
  # One error of ours (Fast DDS's own lines, "Fast DDS <category>: ...", may come before it).
  [ "$(grep -E 'error' "$work/out.txt" | grep -vcE '\] Fast DDS [A-Z_]+: ')" -eq 1 ] || { cat "$work/out.txt" >&2; fail "$what: not one message"; }
}
for exe in quad_plant quad_observer quad_position quad_attitude; do
  check "$exe, bad scenario" "bad.yaml:[0-9]+: vehicles\[0\]\.gains\.k_eps: must be > 0" \
    "$bin/$exe" --scenario "$work/bad.yaml" --domain "$domain"
  check "$exe, bad --vehicles" "--vehicles '0,7': vehicle 7 is not in the scenario" \
    "$bin/$exe" --scenario "$src/deploy/scenarios/paper.yaml" --vehicles 0,7 --domain "$domain"
  check "$exe, missing QoS file" "nope.xml: QoS profile file not found" \
    "$bin/$exe" --scenario "$src/deploy/scenarios/paper.yaml" --qos "$work/nope.xml" --domain "$domain"
done
check "quad_recorder, bad scenario" "bad.yaml:[0-9]+: vehicles\[0\]\.gains\.k_eps: must be > 0" \
  "$bin/quad_recorder" --scenario "$work/bad.yaml" --out "$work/rec" --domain "$domain"
check "quad_launch, bad scenario" "bad.yaml:[0-9]+: vehicles\[0\]\.gains\.k_eps: must be > 0" \
  "$bin/quad_launch" --scenario "$work/bad.yaml" --out "$work/l" --domain "$domain"
check "quad_launch, bad --start-delay" "expected ROLE=SECONDS" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" --start-delay pilot=3 --domain "$domain"
# Deployment files (the scenario path in them is relative to the file: keep them beside it).
sed 's/^transport:/transprt:/' "$src/deploy/deployments/three_hosts.yaml" > "$work/bad_key.yaml"
check "quad_launch, unknown deployment key" "bad_key.yaml:[0-9]+: transprt: unknown key" \
  "$bin/quad_launch" --deploy "$work/bad_key.yaml" --host plant-host --domain "$domain"
printf 'scenario: paper.yaml\n{a: 1}: 2\n' > "$work/bad_node.yaml"
check "quad_launch, a mapping as a deployment key" "bad_node.yaml:2: .*a value or key of the wrong kind" \
  "$bin/quad_launch" --deploy "$work/bad_node.yaml" --host plant-host --domain "$domain"
echo '<dds><profiles><oops' > "$work/broken.xml"
check "quad_plant, broken QoS XML" "broken.xml: not a valid Fast DDS XML profile file" \
  "$bin/quad_plant" --scenario "$src/deploy/scenarios/paper.yaml" --qos "$work/broken.xml" --domain "$domain"
# A usage error exits 2 (CLI11's own codes are 105, 109, ...); --version exits 0.
usage() {  # usage WHAT PATTERN COMMAND...
  local what=$1 pattern=$2; shift 2
  set +e; "$@" > "$work/out.txt" 2>&1; local rc=$?; set -e
  [ $rc -eq $EXIT_BAD_INPUT ] || { cat "$work/out.txt" >&2; fail "$what: exit status $rc (expected 2)"; }
  grep -qE -- "$pattern" "$work/out.txt" || { cat "$work/out.txt" >&2; fail "$what: no '$pattern'"; }
}
for exe in quad_plant quad_observer quad_position quad_attitude quad_recorder quad_launch \
           quad_reference quadctl; do
  args=(--scenario "$work/bad.yaml" --bogus)
  [ "$exe" != quad_recorder ] && [ "$exe" != quad_reference ] || args+=(--out "$work/rec")
  [ "$exe" != quadctl ] || args=(fault clear --bogus)
  usage "$exe, unknown option" "not expected: --bogus" "$bin/$exe" "${args[@]}"
  "$bin/$exe" --version > "$work/version.txt" || fail "$exe --version: exit status $?"
  grep -qE '^quad_dds [0-9]+\.[0-9]+\.[0-9]+ \(' "$work/version.txt" || fail "$exe --version: $(cat "$work/version.txt")"
done
usage "quad_launch --timeout nan" "--timeout: must be a finite number > 0, got 'nan'" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" --timeout nan --domain "$domain"
usage "quad_launch --scene-hz nan" "--scene-hz: must be a finite number, got 'nan'" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" --scene-hz nan --domain "$domain"
usage "quad_recorder --scene-hz nan" "--scene-hz: must be a finite number, got 'nan'" \
  "$bin/quad_recorder" --scenario "$src/deploy/scenarios/paper.yaml" --scene-hz nan --domain "$domain"
# The CSVs written at the end come from run.mcap: not without one, before anything starts.
check "quad_launch --csv end --no-mcap" "--csv end: the CSVs are written from run.mcap, which --no-mcap leaves out" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" --csv end --no-mcap --out "$work/l" --domain "$domain"
check "quad_recorder --csv end --no-mcap" "--csv end: the CSVs are written from run.mcap, which --no-mcap leaves out" \
  "$bin/quad_recorder" --scenario "$src/deploy/scenarios/paper.yaml" --csv end --no-mcap --out "$work/rec" --domain "$domain"
usage "quad_launch --csv sometimes" "--csv: sometimes not in \{auto,live,end\}" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" --csv sometimes --domain "$domain"
usage "quad_launch --timeout abc" "--timeout" \
  "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" --timeout abc --domain "$domain"
usage "quad_plant --transport-loss inf" "--transport-loss: must be a finite number, got 'inf'" \
  "$bin/quad_plant" --scenario "$src/deploy/scenarios/paper.yaml" --transport-loss inf --domain "$domain"
usage "quad_launch -D 999" "--domain" "$bin/quad_launch" --scenario "$src/deploy/scenarios/paper.yaml" -D 999
sed 's/^duration: \(.*\)$/duration: \1\nduration: 1/' "$src/deploy/scenarios/paper.yaml" > "$work/twice.yaml"
check "quad_launch, a key given twice" "twice.yaml:[0-9]+: key 'duration' given twice \(lines [0-9]+ and [0-9]+\)" \
  "$bin/quad_launch" --scenario "$work/twice.yaml" --out "$work/l" --domain "$domain"
# 600 vehicles: the 512 that fleet_scenario.py makes at most, and 88 more far beyond them.
python3 "$src/deploy/fleet_scenario.py" 512 -o "$work/big.yaml"
for i in $(seq 512 599); do
  printf '  - id: %d\n    initial: {position: [%d.5, 1000.5, 0]}\n    observer_initial: {position: [%d.5, 1000.5, 0]}\n    trajectory: {type: circle, centre: [%d.0, 1000.0, 2.0]}\n' \
    "$i" "$((10 * i))" "$((10 * i))" "$((10 * i))" >> "$work/big.yaml"
done
check "quad_launch, more vehicles than a run takes" "big.yaml: 600 vehicles; a run takes at most 512" \
  "$bin/quad_launch" --scenario "$work/big.yaml" --out "$work/big" --domain "$domain"
check "quad_plant, more vehicles than a run takes" "big.yaml: 600 vehicles; a run takes at most 512" \
  "$bin/quad_plant" --scenario "$work/big.yaml" --domain "$domain"
[ ! -e "$work/l/vehicle_0.csv" ] || fail "the launcher started a run with a bad scenario"
assert_none_left
pass "every process rejects a bad scenario, vehicle list, QoS file, option or value with exit 2 and one message"
