#!/usr/bin/env bash
# deploy/profile_security.sh, as docs/performance.md ("DDS Security's cost") uses it: a
# secured 8-vehicle lock-step run with uprobes on Fast DDS's crypto transform. What it must
# show, per step: the loop's six deliveries are six decoded RTPS messages; with payload
# protection (make_security.sh's default) also six decoded payloads, and a session key
# derived again for every decode (message and payload); with --data-protection NONE no
# payload is encoded or decoded and the derivations follow the message decodes alone.
# Needs root and uprobes (tracefs), as CI runs the suite: it fails, and says so, without them.
set -euo pipefail
bin=$1 src=$2 domain=$3
[ "$(id -u)" = 0 ] || { echo "FAIL: needs root (uprobes; run the suite as root, as CI does)" >&2; exit 1; }
out=$(mktemp -d "${TMPDIR:-/tmp}/quad_profsec.XXXXXX")
profile() {  # profile NAME ARGS...: the table in NAME.txt
  local name=$1; shift
  BUILD_DIR=$(cd "$bin/.." && pwd) "$src/deploy/profile_security.sh" 8 --domain "$domain" "$@" \
    > "$out/$name.txt" 2> "$out/$name.err" ||
    { cat "$out/$name.txt" "$out/$name.err" >&2; echo "FAIL: profile_security.sh $* failed (kept: $out)" >&2; exit 1; }
  cat "$out/$name.txt"
}
per_step() {  # per_step NAME CALL: that call's count per step
  awk -v c="$2" '$1 == c {print $3; found = 1} END {exit !found}' "$out/$1.txt" ||
    { echo "FAIL: no '$2' row in $1 (kept: $out)" >&2; exit 1; }
}
check() {  # check WHAT PYTHON-EXPRESSION
  python3 -c "import sys; sys.exit(0 if ($2) else 1)" || { echo "FAIL: $1 (kept: $out)" >&2; exit 1; }
}
profile payload
profile none --data-protection NONE
md=$(per_step payload message_decode) pd=$(per_step payload payload_decode)
pe=$(per_step payload payload_encode) kd=$(per_step payload key_derivation)
check "payload protection: $md message decodes a step, not the six deliveries" "5.5 <= $md <= 7"
check "payload protection: $pd payload decodes a step, not the six deliveries" "5.5 <= $pd <= 7"
check "payload protection: $pe payload encodes a step, not one per written set (4)" "3.5 <= $pe <= 5"
check "payload protection: $kd key derivations for $md + $pd decodes a step" "$kd >= 0.95 * ($md + $pd)"
md0=$(per_step none message_decode) pd0=$(per_step none payload_decode)
pe0=$(per_step none payload_encode) kd0=$(per_step none key_derivation)
check "--data-protection NONE: payloads still encoded or decoded ($pe0, $pd0 a step)" "$pd0 == 0 and $pe0 == 0"
check "--data-protection NONE: $md0 message decodes a step" "5.5 <= $md0 <= 7"
check "--data-protection NONE: $kd0 key derivations for $md0 decodes a step" "$md0 * 0.95 <= $kd0 < $kd * 0.75"
rm -rf "$out"
echo "ok: a secured step decodes 6 messages and 6 payloads, deriving a key for each; without payload protection only the messages"
