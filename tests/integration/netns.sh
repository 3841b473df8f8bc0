# Network-namespace hosts for the multi-machine tests (sourced after lib.sh). Needs root and
# iproute2; without them the test fails, loudly, never passes. Each host is a namespace
# qd<domain>-<name> with one veth link to a bridge qbr<domain> in the root namespace and the
# address 198.18.<domain>.<i> (198.18.0.0/15 is reserved for benchmarks), loopback up and a
# multicast route on its link. Everything is removed on exit, however the test ends.
netns_hosts=()

netns_require() {
  [ "$(id -u)" = 0 ] || fail "needs root to create network namespaces (run the suite as root, as CI does)"
  command -v ip > /dev/null || fail "needs iproute2 ('ip'; deploy/setup.sh installs it)"
  ip netns add "qd$domain-probe" 2>/dev/null || fail "cannot create a network namespace here ('ip netns add' failed)"
  ip netns del "qd$domain-probe"
}

netns_ns() { echo "qd$domain-$1"; }          # netns_ns HOST: its namespace
netns_addr() { echo "198.18.$domain.$2"; }   # netns_addr HOST INDEX: its address
netns_if() { echo "vq${domain}p$1"; }        # netns_if INDEX: the host's end of its link

# netns_up NAME...: hosts 1, 2, ... with those names, on one bridge.
netns_up() {
  local i=0 name ns
  ip link add "qbr$domain" type bridge
  ip link set "qbr$domain" up
  for name in "$@"; do
    i=$((i + 1))
    ns=$(netns_ns "$name")
    ip netns add "$ns"
    netns_hosts+=("$name")
    ip link add "vq${domain}h$i" type veth peer name "$(netns_if $i)"
    ip link set "$(netns_if $i)" netns "$ns"
    ip link set "vq${domain}h$i" master "qbr$domain" up
    ip -n "$ns" link set lo up
    ip -n "$ns" addr add "$(netns_addr "$name" $i)/24" dev "$(netns_if $i)"
    ip -n "$ns" link set "$(netns_if $i)" up
    ip -n "$ns" route add 224.0.0.0/4 dev "$(netns_if $i)"
  done
}

# netns_no_multicast: removes every host's multicast route (discovery must do without).
netns_no_multicast() {
  local i=0 name
  for name in "${netns_hosts[@]}"; do
    i=$((i + 1))
    ip -n "$(netns_ns "$name")" route del 224.0.0.0/4 dev "$(netns_if $i)"
  done
}

# netns_link INDEX up|down: the host's link, from the bridge side.
netns_link() { ip link set "vq${domain}h$1" "$2"; }

netns_down() {
  local name ns
  for name in "${netns_hosts[@]}"; do
    ns=$(netns_ns "$name")
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null || true
    ip netns del "$ns" 2>/dev/null || true
  done
  ip link del "qbr$domain" 2>/dev/null || true
  netns_hosts=()
}

# lib.sh's cleanup runs after this one (both on EXIT). A discovery server (`fastdds
# discovery`) is a participant of domain 0 whatever the run's domain: its files too.
trap 'rc=$?; netns_down; sleep 0.2; shm_cleanup 0 "$marker"; (exit $rc); cleanup' EXIT

# Three hosts, as a deployment: plant-host (the plants), control-host (the
# three controllers), monitor-host (the recorder), UDP only, flying the fleet's first 4
# vehicles for SECONDS in real time. netns_deployment SECONDS DISCOVERY writes
# $work/hosts.yaml (DISCOVERY: the file's discovery value).
netns_deployment() {
  fleet4 "$1" "$work/fleet4.yaml"
  cat > "$work/hosts.yaml" <<YAML
scenario: fleet4.yaml
discovery: $2
transport: udp
hosts:
  - {name: plant-host, address: $(netns_addr plant-host 1), run: [plant]}
  - {name: control-host, address: $(netns_addr control-host 2), run: [observer, position, attitude]}
  - {name: monitor-host, address: $(netns_addr monitor-host 3), run: [recorder]}
YAML
  netns_up plant-host control-host monitor-host
}

# Starts the run from plant-host with --all (the other hosts' launchers through
# `ip netns exec`); sets $launcher.
netns_fly() {
  ip netns exec "$(netns_ns plant-host)" "$bin/quad_launch" --deploy "$work/hosts.yaml" \
    --host plant-host --all --remote "ip netns exec qd$domain-{host}" -o "$work/rt" -D "$domain" \
    -m realtime --no-figures --timeout 120 "$@" > "$work/launch.log" 2>&1 &
  launcher=$!
}

# Fails unless the recording shows every vehicle converged.
netns_assert_converged() {
  converged "$work/rt" 4 0.05
}
