# Sourced by scripts that run flights on one DDS domain (tests/lib.sh,
# deploy/fault_sweep.sh, deploy/profile_security.sh). shm_cleanup DOMAIN MARKER removes the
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
