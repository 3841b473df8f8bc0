# Three machines: the plants on one, the three controllers on another, the monitor on a third.
# Start it on each machine with its name:
#   quad_launch --deploy deploy/deployments/three_hosts.yaml --host plant-host -m realtime
# or from one of them, the others over ssh:
#   quad_launch --deploy deploy/deployments/three_hosts.yaml --host plant-host --all -m realtime
# Addresses: the machines' own (these are the namespace test's, from 198.18.0.0/15).
scenario: ../scenarios/fleet.yaml
discovery: multicast          # or {server: control-host, port: 11811}, or {peers: [...]}
transport: udp                # UDP only; "default": shared memory within a machine
hosts:
  - name: plant-host
    address: 198.18.0.1
    run: [plant]
  - name: control-host
    address: 198.18.0.2
    run: [observer, position, attitude]
  - name: monitor-host
    address: 198.18.0.3
    run: [recorder]
