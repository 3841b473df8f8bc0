# Two machines: the plants and the monitor on one (a desk machine), the observer, position
# and attitude controllers on the other. Put each machine's own address below; install the
# Debian package on both (or build the repository at the same path on both). Then on the first:
#   quad_launch --deploy two_machines.yaml --host desk -m realtime
# and on the second:
#   quad_launch --deploy two_machines.yaml --host controllers -m realtime
# (or only the first with --all, which starts the second over ssh: docs/operations.md, "Across machines").
scenario: ../scenarios/fleet.yaml
discovery: multicast      # a network without multicast: {server: desk, port: 11811}
transport: default        # shared memory within a machine, UDP between them
hosts:
  - name: desk
    address: 192.168.1.10
    run: [plant, recorder]
  - name: controllers
    address: 192.168.1.11
    run: [observer, position, attitude]
