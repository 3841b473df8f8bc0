#!/usr/bin/env bash
# quad_mcap_csv and quad_figures RUN.mcap: a run's CSVs made again from its run.mcap alone.
# deploy/scenarios/sensors.yaml for 2 s (four vehicles, one with rotors, wind and noisy sensors,
# so that every column moves), recorded by the reference runner with each compression: the
# CSVs made from the MCAP are byte for byte the ones the runner wrote. A file cut as a killed
# recorder leaves it (whole chunks, no footer) gives exit 5 and CSVs that are a prefix of the
# full ones, whole lines; a damaged byte is refused naming the file and the byte (exit 1); an
# output folder holding CSVs is refused without --force (exit 2); quad_figures draws Figs. 2-6
# from the MCAP. (The distributed recorder's: test_recorder_mcap.)
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"
sed -e 's/^duration: .*/duration: 2.0/' -e 's/^converge_within: .*/converge_within: 100.0/' \
  "$src/deploy/scenarios/sensors.yaml" > "$work/s.yaml"
expect_rc() {  # expect_rc CODE LOG COMMAND...
  local want=$1 log=$2 rc=0
  shift 2
  "$@" > "$log" 2>&1 || rc=$?
  [ $rc = "$want" ] || fail "$*: exit $rc, expected $want: $(tail -n 3 "$log")"
}

for c in zstd lz4 none; do
  expect_rc 0 "$work/$c.log" "$bin/quad_reference" -s "$work/s.yaml" -o "$work/$c" -l warn \
    --mcap-compression "$c"
  expect_rc 0 "$work/$c.csv.log" "$bin/quad_mcap_csv" "$work/$c/run.mcap"
  for f in "$work/$c"/vehicle_*.csv; do
    cmp "$f" "$work/$c/csv_from_mcap/$(basename "$f")" ||
      fail "$c: $(basename "$f") from the MCAP differs from the runner's"
  done
  [ "$(ls "$work/$c"/csv_from_mcap/vehicle_*.csv | wc -l)" = 4 ] || fail "$c: not 4 vehicles"
  pass "$c: the 4 CSVs made from run.mcap are byte for byte the runner's"
done

# A recording cut inside its data section, as a SIGKILL leaves it: exit 5, whole lines, a
# prefix of every full CSV.
full=$work/zstd/run.mcap
head -c $(($(stat -c %s "$full") * 2 / 3)) "$full" > "$work/cut.mcap"
expect_rc 5 "$work/cut.log" "$bin/quad_mcap_csv" "$work/cut.mcap" --out "$work/cut"
grep -q "stops at byte" "$work/cut.log" || fail "the cut file was not reported as stopping early"
for f in "$work/cut"/vehicle_*.csv; do
  whole=$work/zstd/$(basename "$f")
  n=$(wc -l < "$f")
  [ "$n" -gt 1 ] && [ "$n" -lt "$(wc -l < "$whole")" ] || fail "$(basename "$f"): $n lines from the cut file"
  cmp -s "$f" <(head -n "$n" "$whole") || fail "$(basename "$f") from the cut file is not a prefix of the full one"
done
pass "a cut file: exit 5, each CSV a whole-line prefix of the full one"

# A damaged chunk: exit 1 naming the file and the byte; not an MCAP file: exit 1.
cp "$work/none/run.mcap" "$work/bad.mcap"
printf '\xff\xff\xff\xff' | dd of="$work/bad.mcap" bs=1 seek=$(($(stat -c %s "$work/bad.mcap") / 2)) conv=notrunc 2> /dev/null
expect_rc 1 "$work/bad.log" "$bin/quad_mcap_csv" "$work/bad.mcap" --out "$work/bad"
grep -q "bad.mcap: at byte [0-9]*: " "$work/bad.log" || fail "the damage was not named: $(tail -n 2 "$work/bad.log")"
expect_rc 1 "$work/notmcap.log" "$bin/quad_mcap_csv" "$work/zstd/vehicle_0.csv" --out "$work/x"
grep -q "not an MCAP file" "$work/notmcap.log" || fail "a CSV was not refused as 'not an MCAP file'"
expect_rc 2 "$work/missing.log" "$bin/quad_mcap_csv" "$work/nothing.mcap"
pass "damage and a wrong file refused, naming them"

# An output folder with CSVs: refused (exit 2), replaced with --force.
expect_rc 2 "$work/again.log" "$bin/quad_mcap_csv" "$full"
grep -q -- "--force" "$work/again.log" || fail "the refusal does not say --force"
expect_rc 0 "$work/force.log" "$bin/quad_mcap_csv" "$full" --force
pass "an output folder with CSVs needs --force"

# Figures from the MCAP alone, into figures/ beside it.
mkdir "$work/only"
cp "$full" "$work/only/run.mcap"
expect_rc 0 "$work/fig.log" "$bin/quad_figures" "$work/only/run.mcap"
n=$(ls "$work/only/figures"/vehicle_*_fig*.png | wc -l)
[ "$n" = 20 ] || fail "quad_figures run.mcap drew $n vehicle figures, expected 4 x 5"
[ ! -e "$work/only/csv_from_mcap" ] || fail "quad_figures left its CSVs beside the file"
pass "quad_figures run.mcap: Figs. 2-6 of the 4 vehicles"
