#!/usr/bin/env bash
# What a user's terminal shows, on a real pseudo-terminal (script(1)):
# (1) colour in the log's level names on a terminal, none with NO_COLOR set;
# (2) Fast DDS's own log in ours: a QoS file Fast DDS cannot parse makes its XML parser log
#     errors, which appear as our lines ("[time] [launch] [error] Fast DDS XMLPARSER: ..."),
#     never in Fast DDS's own format ("[XMLPARSER Error]");
# (3) every program answers --version with the project's version, exit 0.
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"
command -v script > /dev/null || fail "script(1) not found (util-linux)"
on_tty() {  # on_tty OUT COMMAND...: runs COMMAND on a pseudo-terminal, its output in OUT
  local out=$1
  shift
  script -qec "$*" /dev/null > "$out" 2>&1 || true
}
esc=$'\033['

on_tty "$work/colour.txt" "$bin/quad_reference -s $work/missing.yaml -o $work/x"
grep -q "missing.yaml" "$work/colour.txt" || fail "(1) no error about the missing file: $(cat "$work/colour.txt")"
grep -qF "$esc" "$work/colour.txt" || fail "(1) no colour on a terminal without NO_COLOR"
on_tty "$work/plain.txt" "NO_COLOR=1 $bin/quad_reference -s $work/missing.yaml -o $work/x"
grep -q "missing.yaml" "$work/plain.txt" || fail "(1) NO_COLOR: no error: $(cat "$work/plain.txt")"
! grep -qF "$esc" "$work/plain.txt" || fail "(1) colour with NO_COLOR=1"
pass "(1) colour on a terminal, none with NO_COLOR"

printf '<?xml version="1.0"?>\n<dds><profiles><participant profile_name="x"><rtps><bad_tag>\n' > "$work/broken.xml"
on_tty "$work/fastdds.txt" "$bin/quad_launch -s $src/deploy/scenarios/paper.yaml -o $work/run -D 99 -q $work/broken.xml --no-figures --view none --timeout 30"
sed -i 's/\x1b\[[0-9;]*m//g' "$work/fastdds.txt"  # the level's colour codes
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
[ $n -ge 8 ] || fail "(3) only $n programs found in $bin"
pass "(3) $n programs answer --version ($version)"
