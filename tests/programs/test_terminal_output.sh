#!/usr/bin/env bash
# What a user's terminal shows:
# (1) colour in the log's level names when asked (CLICOLOR_FORCE, as on a terminal), none with
#     NO_COLOR set (it wins), none into a pipe;
# (2) Fast DDS's own log in ours: a QoS file Fast DDS cannot parse makes its XML parser log
#     errors, which appear as our lines ("[time] [launch] [error] Fast DDS XMLPARSER: ..."),
#     before our error that points to them, never in Fast DDS's own format ("[XMLPARSER Error]");
# (3) every program answers --version with the project's version, exit 0, the helper programs
#     (dds_pingpong, dds_probe) too;
# (4) the live table colours its cells as the log does: when forced (CLICOLOR_FORCE, standing
#     for a terminal), never with NO_COLOR set (it wins), never into a file.
bin=$1 src=$2 domain=$3
source "$(dirname "$0")/../lib.sh"
esc=$'\033['
run() {  # run OUT COMMAND...: its output (stdout and stderr) in OUT, whatever its exit
  local out=$1
  shift
  "$@" > "$out" 2>&1 || true
}

run "$work/colour.txt" env CLICOLOR_FORCE=1 "$bin/quad_reference" -s "$work/missing.yaml" -o "$work/x"
grep -q "missing.yaml" "$work/colour.txt" || fail "(1) no error about the missing file: $(cat "$work/colour.txt")"
grep -qF "$esc" "$work/colour.txt" || fail "(1) no colour with CLICOLOR_FORCE=1"
run "$work/plain.txt" env CLICOLOR_FORCE=1 NO_COLOR=1 "$bin/quad_reference" -s "$work/missing.yaml" -o "$work/x"
grep -q "missing.yaml" "$work/plain.txt" || fail "(1) NO_COLOR: no error: $(cat "$work/plain.txt")"
! grep -qF "$esc" "$work/plain.txt" || fail "(1) colour with NO_COLOR=1"
run "$work/pipe.txt" "$bin/quad_reference" -s "$work/missing.yaml" -o "$work/x"
! grep -qF "$esc" "$work/pipe.txt" || fail "(1) colour into a pipe"
pass "(1) colour when forced, none with NO_COLOR, none into a pipe"

printf '<?xml version="1.0"?>\n<dds><profiles><participant profile_name="x"><rtps><bad_tag>\n' > "$work/broken.xml"
run "$work/fastdds.txt" "$bin/quad_launch" -s "$src/deploy/scenarios/paper.yaml" -o "$work/run" -D "$domain" \
  -q "$work/broken.xml" --no-figures --view none --timeout 30
grep -q "\[launch\] \[error\] Fast DDS XMLPARSER" "$work/fastdds.txt" ||
  fail "(2) Fast DDS's parser errors not in our log: $(head -c 600 "$work/fastdds.txt")"
! grep -qE "\[[A-Z_]+ (Error|Warning|Info)\]" "$work/fastdds.txt" ||
  fail "(2) a raw Fast DDS line: $(grep -E "\[[A-Z_]+ (Error|Warning|Info)\]" "$work/fastdds.txt" | head -n 1)"
# Fast DDS's lines come before our error that points to them ("see the Fast DDS log above").
first_fastdds=$(grep -n "Fast DDS XMLPARSER" "$work/fastdds.txt" | head -n 1 | cut -d: -f1)
ours=$(grep -n "not a valid Fast DDS XML profile file" "$work/fastdds.txt" | head -n 1 | cut -d: -f1)
[ -n "$ours" ] && [ "$first_fastdds" -lt "$ours" ] || fail "(2) Fast DDS's lines after the error that points to them"
pass "(2) Fast DDS's log in ours: $(grep -m1 "Fast DDS XMLPARSER" "$work/fastdds.txt" | cut -c1-100)"

version=$(grep -oE "^project\([a-z_]+ VERSION [0-9.]+" "$src/CMakeLists.txt" | grep -oE "[0-9.]+$")
[ -n "$version" ] || fail "(3) no project version in CMakeLists.txt"
n=0
for p in "$bin"/quad_* "$bin"/quadctl; do
  [ -x "$p" ] && [ -f "$p" ] || continue
  out=$("$p" --version 2>&1) || fail "(3) $(basename "$p") --version exited $?: $out"
  echo "$out" | grep -q "$version" || fail "(3) $(basename "$p") --version: '$out' (expected $version)"
  n=$((n + 1))
done
for p in "$bin/dds_pingpong" "$bin/dds_probe"; do
  out=$("$p" --version 2>&1) || fail "(3) $(basename "$p") --version exited $?: $out"
  echo "$out" | grep -q "$version" || fail "(3) $(basename "$p") --version: '$out'"
  n=$((n + 1))
done
[ $n -ge 10 ] || fail "(3) only $n programs found in $bin"
pass "(3) $n programs answer --version ($version)"

sed 's/^duration: .*/duration: 2.0/' "$src/deploy/scenarios/paper.yaml" > "$work/short.yaml"
table() {  # table OUT ENV...: a lock-step run with the live table into OUT (not a terminal)
  local out=$1; shift
  rm -rf "$work/tab"
  env "$@" "$bin/quad_launch" -s "$work/short.yaml" -o "$work/tab" -D "$domain" --no-figures \
    --view table --timeout 60 > "$out" 2>&1 || true
  grep -q "vehicle" "$out" || fail "(4) no table in $out: $(head -c 400 "$out")"
}
colour_codes() { grep -caE $'\033\\[[0-9;]*m' "$1" || true; }
# CLICOLOR_FORCE stands for a terminal (the suite may run where no pseudo-terminal can be made,
# as in a pristine root); the table's colour follows the same rule as the log's.
table "$work/forced.txt" CLICOLOR_FORCE=1
[ "$(colour_codes "$work/forced.txt")" -gt 0 ] || fail "(4) no colour in the table with CLICOLOR_FORCE=1"
table "$work/nocolor.txt" CLICOLOR_FORCE=1 NO_COLOR=1
[ "$(colour_codes "$work/nocolor.txt")" = 0 ] ||
  fail "(4) NO_COLOR: $(colour_codes "$work/nocolor.txt") line(s) with colour codes"
table "$work/plain.txt"
[ "$(colour_codes "$work/plain.txt")" = 0 ] || fail "(4) colour in a table into a file"
pass "(4) the live table: coloured when forced, plain with NO_COLOR and into a file"
