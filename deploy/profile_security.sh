#!/usr/bin/env bash
# What DDS Security costs a lock-step step, counted: one secured run of N vehicles (loop alone,
# 10 s simulated, make_security.sh's governance) with a uprobe on each of Fast DDS's
# AES-GCM-GMAC transform calls (whole-message and payload encode and decode, and the session
# key derivation, which Fast DDS 2.9 repeats for every message it decodes); prints each call's
# count per lock-step step and the run's steps/s.
#   deploy/profile_security.sh [N] [--data-protection KIND] [--domain D]   (default 8
#   vehicles; KIND as make_security.sh's, default ENCRYPT; DDS domain D, default 103)
# Needs root and the kernel's tracefs (/sys/kernel/tracing, uprobes; mounted for the run if it
# is not). The probes count calls in every process of the machine that uses the library: run
# nothing else secured meanwhile.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
n=8 protection=ENCRYPT domain=103
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --data-protection) [ $# -ge 2 ] || { echo "profile_security.sh: --data-protection needs a value" >&2; exit 2; }
      protection=$2; shift 2
      [[ "$protection" =~ ^(ENCRYPT|SIGN|NONE)$ ]] || { echo "profile_security.sh: --data-protection '$protection': ENCRYPT, SIGN or NONE" >&2; exit 2; } ;;
    --domain) [ $# -ge 2 ] || { echo "profile_security.sh: --domain needs a value" >&2; exit 2; }
      domain=$2; shift 2
      [[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || { echo "profile_security.sh: --domain '$domain': 0 to 232" >&2; exit 2; } ;;
    -*) echo "profile_security.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) n=$1; shift
      [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "profile_security.sh: N '$n': a positive whole number" >&2; exit 2; } ;;
  esac
done
bin=${BUILD_DIR:-$here/build}/bin
[ -x "$bin/quad_launch" ] || { echo "profile_security.sh: build first (deploy/setup.sh)" >&2; exit 2; }
[ "$(id -u)" = 0 ] || { echo "profile_security.sh: needs root (uprobes)" >&2; exit 2; }
lib=$(ldd "$bin/quad_plant" | awk '/libfastrtps\.so/ {print $3}')
[ -f "$lib" ] || { echo "profile_security.sh: libfastrtps not found from $bin/quad_plant" >&2; exit 2; }
source "$here/deploy/shm_cleanup.sh"
work=$(mktemp -d); touch "$work/.started"
group=quad_security_$$
tracing=/sys/kernel/tracing mounted=0
cleanup() {  # the probes, the run's shared-memory files (its processes have ended), the folder
  if [ -w "$tracing/uprobe_events" ]; then
    for e in "$tracing/events/$group"/*/enable; do [ -f "$e" ] && echo 0 > "$e"; done
    local ours; ours=$(grep "^p:$group/" "$tracing/uprobe_events" | sed 's/^p:\([^ ]*\).*/-:\1/' || true)
    [ -z "$ours" ] || echo "$ours" >> "$tracing/uprobe_events"
  fi
  [ $mounted = 0 ] || umount "$tracing" || true
  shm_cleanup "$domain" "$work/.started"
  rm -rf "$work"
}
trap cleanup EXIT
# tracefs is where the kernel takes uprobes; systemd mounts it at boot, a chroot or a
# container may not have it: then it is mounted for this run and unmounted after.
if [ ! -e "$tracing/uprobe_events" ] && mount -t tracefs tracefs "$tracing" 2>/dev/null; then
  mounted=1
fi
[ -w "$tracing/uprobe_events" ] ||
  { echo "profile_security.sh: no writable $tracing/uprobe_events, and tracefs could not be mounted there (a kernel with tracefs and uprobes)" >&2; exit 2; }
# name  the AESGCMGMAC_Transform method's mangled tail (nm -D), one per call counted
probes="key_derivation 18compute_sessionkeyERSt5arrayIhLm32EEbRK
message_encode 19encode_rtps_message
message_decode 19decode_rtps_message
payload_encode 25encode_serialized_payload
payload_decode 25decode_serialized_payload"
# A symbol's file offset: its address less its loadable segment's address plus that
# segment's file offset (readelf's program headers).
offset() {
  python3 - "$lib" "$1" <<'PY'
import subprocess, sys
lib, addr = sys.argv[1], int(sys.argv[2], 16)
for line in subprocess.run(["readelf", "-lW", lib], capture_output=True, text=True, check=True).stdout.splitlines():
    f = line.split()
    if f and f[0] == "LOAD":
        off, vaddr, size = int(f[1], 16), int(f[2], 16), int(f[5], 16)
        if vaddr <= addr < vaddr + size:
            print(hex(addr - vaddr + off)); break
else:
    sys.exit("address %x in no loadable segment of %s" % (addr, lib))
PY
}
symbols=$(nm -D "$lib")
while read -r name tail; do
  addr=$(echo "$symbols" | grep "AESGCMGMAC_Transform$tail" | awk '{print $1}')
  [ "$(echo "$addr" | wc -w)" = 1 ] || { echo "profile_security.sh: $name: not one symbol in $lib" >&2; exit 1; }
  echo "p:$group/$name $lib:$(offset "$addr")" >> "$tracing/uprobe_events"
done <<< "$probes"
echo 1 > "$tracing/events/$group/enable"
python3 "$here/deploy/fleet_scenario.py" "$n" --duration 10 -o "$work/f.yaml"
"$here/deploy/security/make_security.sh" "$work/sec" --data-protection "$protection" > /dev/null
"$bin/quad_launch" -s "$work/f.yaml" -o "$work/run" -D "$domain" --no-figures --no-recorder \
  --security "$work/sec" > "$work/launch.log" 2>&1 || { tail "$work/launch.log" >&2; exit 1; }
line=$(grep -o 'finished [0-9]* steps in [0-9.]* s ([0-9]* steps/s)' "$work/run/logs/plant-0.log")
echo "$line (payload protection $protection, $n vehicles)"
steps=$(echo "$line" | awk '{print $2}')
# uprobe_profile: file, event (without its group), hits (the counts include start-up and
# discovery: a few thousand calls).
echo "call                 count  per step"
while read -r name _; do
  awk -v lib="$lib" -v e="$name" -v s="$steps" \
    '$1 == lib && $2 == e {printf "%-16s %9d  %8.2f\n", e, $3, $3 / s}' "$tracing/uprobe_profile"
done <<< "$probes"
