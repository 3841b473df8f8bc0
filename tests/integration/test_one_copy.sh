#!/usr/bin/env bash
# A real-time loop sample to a reader on this host goes once, by shared memory
# (quad/dds/shm_first_udp.h): Fast DDS 2.9 alone also sends every BEST_EFFORT sample set by UDP
# to the reader's 127.0.0.1 port. strace watches the plant's sendto calls for 1 s of a flight of
# 8 vehicles at 250 Hz: none may go to a user-traffic port of the run (RTPS's port mapping:
# 7400 + 250 d + 11 + 2 i, an odd offset from the domain's base; the build before sent its
# measurement sets there, 500 a second, 90 in a traced second), while its discovery
# announcements (the even, metatraffic ports) still go, so the trace saw the plant send.
source "$(dirname "$0")/../lib.sh" "$@"
command -v strace > /dev/null || fail "needs strace (deploy/setup.sh test installs it)"
python3 "$src/deploy/fleet_scenario.py" 8 --duration 6 --control-hz 250 --physics-hz 1000 \
  -o "$work/fleet8.yaml" > /dev/null
"$bin/quad_launch" -s "$work/fleet8.yaml" -m realtime -D "$domain" -o "$work/rt" --no-figures \
  --view log > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "clock started" "$work/rt/logs/plant-0.log" 60
plant=$(pgrep -P "$launcher" -x quad_plant) || fail "no plant process under the launcher"
sleep 1
timeout -s INT 1 strace -f -qq -e trace=sendto -o "$work/sendto.txt" -p "$plant" \
  2> "$work/strace.err" || true
[ -s "$work/sendto.txt" ] ||
  fail "strace could not watch the plant (pid $plant): $(head -c 300 "$work/strace.err")"
read -r user meta < <(python3 - "$work/sendto.txt" "$domain" <<'PY'
import re, sys
base = 7400 + 250 * int(sys.argv[2])
user = meta = 0
for line in open(sys.argv[1]):
    m = re.search(r'sin_port=htons\((\d+)\), sin_addr=inet_addr\("127\.0\.0\.1"\)', line)
    if m and "sendto(" in line:
        if (int(m.group(1)) - base) % 2:
            user += 1
        else:
            meta += 1
print(user, meta)
PY
)
[ "$meta" -gt 0 ] || fail "the trace saw no sendto of the plant at all ($work/sendto.txt)"
[ "$user" = 0 ] || fail "the plant sent $user datagram(s) by UDP to the run's user-traffic ports in 1 s: samples to local readers went twice"
wait_realtime "$launcher" "$work/launch.log" "$work/rt"
pass "1 s of the plant: $meta discovery datagrams, no sample by UDP to a reader on this host"
