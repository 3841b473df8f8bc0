# Sourced by scripts that run flights on one DDS domain (tests/lib.sh, deploy/profile_security.sh,
# deploy/chaos.sh; the measurement tools through deploy/benchlib.py). shm_cleanup DOMAIN MARKER removes the
# Fast DDS shared-memory files in /dev/shm that are surely that run's and dead: created since
# MARKER (a file touched when the run started) and either a port file of DOMAIN's port range
# (7400 + 250 DOMAIN ... + 249) or a participant segment no process maps; with either, its
# _el/_sl lock files and the port semaphores (`fastdds shm clean` misses the _sl files).
# Never another run's live files. (A killed process leaves its files behind.)
shm_cleanup() {
  local domain=$1 marker=$2 f base n
  local lo=$((7400 + 250 * domain)) hi=$((7400 + 250 * domain + 249))
  for f in $(find /dev/shm -maxdepth 1 \( -name 'fastrtps_*' -o -name 'fast_datasharing_*' \
               -o -name 'sem.fastrtps_port*_mutex' \) -newer "$marker" 2>/dev/null); do
    base=${f%_el}; base=${base%_sl}; base=${base%_mutex}; base=${base/sem.fastrtps_/fastrtps_}
    if [[ $base =~ /fastrtps_port([0-9]+)$ ]]; then
      n=${BASH_REMATCH[1]}
      [ "$n" -ge $lo ] && [ "$n" -le $hi ] || continue
    fi
    grep -qs -- "$base" /proc/[0-9]*/maps 2>/dev/null && continue
    grep -qs -- "$f" /proc/[0-9]*/maps 2>/dev/null && continue
    rm -f "$f"
  done
}

# domain_pids DOMAIN: the processes started with `--domain DOMAIN`, less this shell, its
# ancestors and its own forks (a script given --domain itself, as fault_sweep.py is, would
# otherwise stop itself).
domain_pids() {
  local me p q keep=" "
  me=$(tr '\0' ' ' < /proc/$$/cmdline)
  p=$$
  while [ "${p:-1}" -gt 1 ]; do
    keep+="$p "
    p=$(sed 's/.*) //' "/proc/$p/stat" 2>/dev/null | cut -d' ' -f2)
  done
  for q in $(pgrep -f -- "--domain $1( |$)"); do
    [[ $keep == *" $q "* ]] && continue
    [ "$(tr '\0' ' ' < "/proc/$q/cmdline" 2>/dev/null)" = "$me" ] && continue
    echo "$q"
  done
}

# stop_domain DOMAIN MARKER: kills (SIGKILL) every process of domain_pids DOMAIN, waits until
# they are gone (5 s at most: a killed process keeps its segments mapped while it exits; 0.2 s
# was too short for the 34 processes of a failed 64-vehicle start), then removes the
# shared-memory files they left (shm_cleanup). The one way the scripts and tests end a
# domain's run.
stop_domain() {
  local domain=$1 marker=$2 i pids
  pids=$(domain_pids "$domain")
  [ -z "$pids" ] || kill -KILL $pids 2>/dev/null || true
  for i in $(seq 50); do [ -n "$(domain_pids "$domain")" ] || break; sleep 0.1; done
  shm_cleanup "$domain" "$marker"
}
