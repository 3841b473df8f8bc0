# The programs end to end, as a user runs them.
add_test(NAME reference_run_and_figures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_reference_and_figures.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME programs_reject_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME fleet_trajectories_do_not_collide
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fleet_separation.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME robustness_study_small_grid
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_robustness_study.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
# run.mcap read by @mcap/core and @foxglove/omgidl-serialization (tests/node, npm ci).
add_test(NAME reference_mcap_read_by_foxglove_libraries
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_reference_mcap.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
# quad_mcap_csv and quad_figures RUN.mcap: the CSVs again from run.mcap, byte for byte.
add_test(NAME mcap_csv_equals_the_recording
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_mcap_csv.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
# NO_COLOR and CLICOLOR_FORCE, Fast DDS's log in ours, --version.
quad_test_domain(domain)
add_test(NAME programs_terminal_output
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_terminal_output.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${domain})
# quad_replay streams a recording larger than its data limit (prlimit); the port from a domain.
quad_test_domain(domain)
add_test(NAME replay_streams_a_recording_larger_than_its_memory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_memory.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${domain})
set_tests_properties(reference_run_and_figures programs_reject_bad_input
  fleet_trajectories_do_not_collide robustness_study_small_grid
  reference_mcap_read_by_foxglove_libraries programs_terminal_output mcap_csv_equals_the_recording
  replay_streams_a_recording_larger_than_its_memory PROPERTIES LABELS programs TIMEOUT 300)
# Real-time flights (3 of 8 s): alone, like the other real-time tests.
quad_test_domain(domain)
add_test(NAME fault_sweep_small_grid
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fault_sweep.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${domain})
set_tests_properties(fault_sweep_small_grid PROPERTIES LABELS programs TIMEOUT 300 RUN_SERIAL TRUE)
# deploy/profile_security.sh's counts of Fast DDS's crypto calls (root: uprobes), two secured
# lock-step runs: alone, as their start-ups are staggered and timed.
quad_test_domain(domain)
add_test(NAME profile_security_counts_crypto_calls
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_profile_security.sh
          ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${domain})
set_tests_properties(profile_security_counts_crypto_calls PROPERTIES LABELS programs TIMEOUT 300 RUN_SERIAL TRUE)
