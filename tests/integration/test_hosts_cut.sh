#!/usr/bin/env bash
# The three namespace hosts of test_hosts_multicast; 6 s into the flight the controllers'
# host is cut off (its link down) for 1 s: the plant hears no command and every vehicle goes
# into the failsafe after its timeout (0.25 s); with the link back the commands return, the
# failsafe ends and the flight finishes converged; the recording has the cut's gap (exit 5).
source "$(dirname "$0")/../lib.sh" "$@"
source "$(dirname "$0")/netns.sh"
netns_require
netns_deployment 20 multicast
netns_fly
wait_log "loop closed" "$work/rt/logs/plant-plant-host.log" 60
sleep 6
netns_link 2 down
sleep 1
netns_link 2 up
wait_expect $EXIT_RECORDING_GAPS $launcher "$work/launch.log"
for v in 0 1 2 3; do assert_failsafe_and_back "$work/rt" plant-plant-host $v; done
netns_assert_converged
pass "controllers' host cut off 1 s: failsafe after 0.25 s, recovered, converged"
