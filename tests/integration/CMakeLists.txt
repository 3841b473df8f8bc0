# Multi-process tests over real Fast DDS processes. Each gets its own DDS domain id (from
# quad_test_domain) and cleans up the processes and shared-memory files it leaves (lib.sh).
set(bin ${CMAKE_BINARY_DIR}/bin)
function(quad_integration_test name timeout)
  quad_test_domain(domain)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${bin} ${PROJECT_SOURCE_DIR} ${domain})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT ${timeout} ${ARGN})
endfunction()

quad_integration_test(test_lockstep_equals_reference 300)
quad_integration_test(test_fleet_lockstep 600 RUN_SERIAL TRUE)
quad_integration_test(test_realtime_paper 200 RUN_SERIAL TRUE)
quad_integration_test(test_late_joiner 200)
quad_integration_test(test_killed_child 200)
quad_integration_test(test_truth_readers 200)
quad_integration_test(test_bad_configuration 120)
# Real time (SCHED_FIFO loop): alone, like every real-time test. In a CI run beside two
# lock-step tests, its check script did not get to its first request for 18 s.
quad_integration_test(test_dashboard_json 200 RUN_SERIAL TRUE)
# Headless Chromium beside a real-time fleet: alone, so the browser's start does not compete
# with other tests for the 2 cores.
quad_integration_test(test_dashboard_browser 300 RUN_SERIAL TRUE)
quad_integration_test(test_monitor_independence 400)
quad_integration_test(test_link_events 200 RUN_SERIAL TRUE)
quad_integration_test(test_two_monitors 200)
quad_integration_test(test_recorder_silence 120)
quad_integration_test(test_fault_injection 300 RUN_SERIAL TRUE)
quad_integration_test(test_failsafe 300 RUN_SERIAL TRUE)
# The failsafe through the rotors from 170 deg of tilt (real time, alone).
quad_integration_test(test_failsafe_tilted 200 RUN_SERIAL TRUE)
quad_integration_test(test_overload 120 RUN_SERIAL TRUE)
quad_integration_test(test_one_copy 120 RUN_SERIAL TRUE)
quad_integration_test(test_machine_stall 120 RUN_SERIAL TRUE)
quad_integration_test(test_delay_recording 200 RUN_SERIAL TRUE)
quad_integration_test(test_crashed_vehicle 120)
quad_integration_test(test_foxglove_live 200 RUN_SERIAL TRUE)
quad_integration_test(test_foxglove_clients 200)  # its checks hold under load: not serial
# Kill and restart, hot standby: real time, alone. (They were out of the suite while Fast DDS
# 2.9's EXCLUSIVE ownership sometimes kept a vehicle with a SIGKILLed writer; the readers
# arbitrate now, owner_arbiter.h.)
quad_integration_test(test_restart 300 RUN_SERIAL TRUE)
quad_integration_test(test_standby 300 RUN_SERIAL TRUE)
quad_integration_test(test_transport_loss 300)
quad_integration_test(test_stale_input 300 RUN_SERIAL TRUE)
# Network-namespace hosts (netns.sh; root): real time, alone.
quad_integration_test(test_hosts_multicast 300 RUN_SERIAL TRUE)
quad_integration_test(test_hosts_server 300 RUN_SERIAL TRUE)
quad_integration_test(test_hosts_cut 300 RUN_SERIAL TRUE)
# DDS Security (deploy/security): identities, permissions, refusals.
quad_integration_test(test_security 300)
# Bad samples injected into a real-time flight (quadctl inject): refused, counted, reported.
quad_integration_test(test_bad_samples 300 RUN_SERIAL TRUE)
# A secure lock-step flight with an intruder beside it. Fast DDS 2.9's authentication between
# two participants sometimes never completes (about 1 secure start in 5 on 2 cores); the
# launcher starts such a process again (--startup-retries), which the test reports.
quad_integration_test(test_security_flight 300)
# Real time: alone, like every real-time test.
quad_integration_test(test_security_realtime 200 RUN_SERIAL TRUE)
# What a secure run leaves readable on the wire (a capture on lo; root).
quad_integration_test(test_security_wire 300)
# Start-up retries made deterministic (a late attitude controller, a short match timeout).
quad_integration_test(test_startup_retry 200)
# Two runs at once on one domain (partitions by run id).
quad_integration_test(test_two_runs 400 RUN_SERIAL TRUE)
# A reader written with Eclipse Cyclone DDS joins a run by its partition.
quad_integration_test(test_cyclone_reader 200 RUN_SERIAL TRUE)
# The dashboard under 100 event clients and 300 half-open sockets during a flight.
quad_integration_test(test_dashboard_load 200 RUN_SERIAL TRUE)
# A full disk while recording (a file-size limit).
quad_integration_test(test_full_disk 200)
# A 60-second chaos soak (deploy/chaos.sh): kills, restarts, faults, CPU hogs.
quad_integration_test(test_chaos 300 RUN_SERIAL TRUE)
quad_integration_test(test_realistic 300 RUN_SERIAL TRUE)
# run.mcap of a lock-step and a real-time run, read by @mcap/core and decoded (tests/node).
quad_integration_test(test_recorder_mcap 300 RUN_SERIAL TRUE)
# Faults set and cleared from the dashboard page in headless Chromium (the write token).
quad_integration_test(test_dashboard_faults 300 RUN_SERIAL TRUE)
# 64 vehicles on the page in headless Chromium: responsive (measured), one vehicle in focus.
quad_integration_test(test_dashboard_fleet 300 RUN_SERIAL TRUE)
# A finished run replayed in the page (quad_launch --replay) in headless Chromium.
quad_integration_test(test_dashboard_replay 200 RUN_SERIAL TRUE)
# The .deb (cpack) installed with apt into a pristine Debian 12 root and flown there (root;
# debootstrap's root and apt's downloads cached in /var/cache/quad-dds-test).
quad_integration_test(test_deb_package 900)
