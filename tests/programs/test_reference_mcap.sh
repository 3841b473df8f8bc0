#!/usr/bin/env bash
# The reference runner's run.mcap, read by the ecosystem's own libraries (tests/node: @mcap/core
# with every CRC and through the index, @foxglove/omgidl-serialization decoding every message
# against the IDL schema the file carries): deploy/scenarios/sensors.yaml for 2 s, four
# vehicles (vehicle 3 with rotors, wind and noisy sensors, so that every truth field moves).
# Each message's numbers equal the CSV's, step by step; the options (compression, decimation,
# --no-mcap, --no-csv) do what they say; and the checker refuses a torn and a corrupted file.
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"
command -v node > /dev/null || fail "node not found (deploy/setup.sh test installs Node.js)"
[ -d "$src/tests/node/node_modules/@mcap/core" ] ||
  fail "tests/node has no node_modules (deploy/setup.sh test runs npm ci there)"
check() { node "$src/tests/node/check_mcap.mjs" "$@"; }
field() { python3 -c "import json,sys; print(json.load(sys.stdin)$1)"; }

# 2 s, converge_within widened (the verdict is not this test's subject: exit 0).
sed -e 's/^duration: .*/duration: 2.0/' -e 's/^converge_within: .*/converge_within: 100.0/' \
  "$src/deploy/scenarios/sensors.yaml" > "$work/s.yaml"
fly() {  # fly OUT [quad_reference options]
  local out=$1 rc=0
  shift
  "$bin/quad_reference" -s "$work/s.yaml" -o "$out" -l warn "$@" > "$out.log" 2>&1 || rc=$?
  [ $rc = $EXIT_OK ] || { cat "$out.log" >&2; fail "quad_reference $* exited $rc"; }
}

# 2 s at 500 Hz: steps 0..1000, 1001 of them; 4 vehicles x 5 topics.
fly "$work/zstd"
report=$(check "$work/zstd/run.mcap" --csv "$work/zstd" --topics 5) || fail "check_mcap refused run.mcap"
echo "$report"
[ "$(echo "$report" | field "['messages']")" -eq $((4 * 5 * 1001)) ] || fail "expected 20020 messages"
[ "$(echo "$report" | field "['decoded']")" -eq $((4 * 5 * 1001)) ] || fail "not every message decoded"
[ "$(echo "$report" | field "['channels']")" -eq 20 ] || fail "expected 20 channels"
[ "$(echo "$report" | field "['schemas']")" -eq 5 ] || fail "expected 5 schemas"
[ "$(echo "$report" | field "['compressions']")" = "['zstd']" ] || fail "chunks not zstd"
[ "$(echo "$report" | field "['chunks']")" -ge 2 ] || fail "expected several 1 MiB chunks"
# Per CSV row: truth 3+3+4+3+4+4+3, estimate 3+3, setpoint 4+3, actuator 3+1+3 = 44 numbers.
[ "$(echo "$report" | field "['compared_numbers']")" -eq $((4 * 1001 * 44)) ] ||
  fail "expected 4 x 1001 x 44 numbers compared with the CSVs"
pass "run.mcap: 20020 messages in zstd chunks, each decoded, 176 176 numbers equal to the CSVs'"

fly "$work/lz4" --mcap-compression lz4 --decimate 10
report=$(check "$work/lz4/run.mcap" --csv "$work/lz4") || fail "check_mcap refused the lz4 file"
[ "$(echo "$report" | field "['compressions']")" = "['lz4']" ] || fail "chunks not lz4"
# Decimated by 10: steps 0, 10, ..., 1000: 101 of them, in the MCAP as in the CSV.
[ "$(echo "$report" | field "['messages']")" -eq $((4 * 5 * 101)) ] || fail "decimation: expected 2020 messages"
fly "$work/none" --mcap-compression none --no-csv
[ ! -e "$work/none/vehicle_0.csv" ] || fail "--no-csv wrote a CSV"
report=$(check "$work/none/run.mcap") || fail "check_mcap refused the uncompressed file"
[ "$(echo "$report" | field "['compressions']")" = "['']" ] || fail "chunks compressed with none asked"
fly "$work/csv_only" --no-mcap
[ ! -e "$work/csv_only/run.mcap" ] && [ -s "$work/csv_only/vehicle_0.csv" ] || fail "--no-mcap"
pass "lz4 and uncompressed chunks, decimation, --no-csv and --no-mcap"

# The checks can fail: a file cut after its first chunk (no summary, no footer) and one with
# a byte of its last chunk flipped are refused, each with its reason.
head -c 700000 "$work/zstd/run.mcap" > "$work/torn.mcap"
if check "$work/torn.mcap" > /dev/null 2> "$work/torn.err"; then fail "a torn file passed"; fi
grep -q "torn\|footer\|Footer\|magic" "$work/torn.err" || fail "torn file: $(cat "$work/torn.err")"
python3 - "$work/none/run.mcap" "$work/flipped.mcap" <<'PY'
import sys
data = bytearray(open(sys.argv[1], "rb").read())
data[len(data) // 2] ^= 0x01  # the middle of the data section: inside a chunk
open(sys.argv[2], "wb").write(data)
PY
if check "$work/flipped.mcap" > /dev/null 2> "$work/flipped.err"; then fail "a corrupted file passed"; fi
grep -qi "crc" "$work/flipped.err" || fail "corrupted file: $(cat "$work/flipped.err")"
pass "a torn and a corrupted file refused ($(head -c 120 "$work/flipped.err"))"
