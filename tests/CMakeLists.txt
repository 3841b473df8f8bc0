# Every multi-process test's own DDS domain id, handed out in order from 21 as the tests are
# declared (quad_test_domain); a test gets it as an argument and never picks one itself.
set_property(GLOBAL PROPERTY QUAD_NEXT_TEST_DOMAIN 21)
function(quad_test_domain out)
  get_property(d GLOBAL PROPERTY QUAD_NEXT_TEST_DOMAIN)
  if(d GREATER 232)
    message(FATAL_ERROR "more multi-process tests than DDS domain ids (21-232)")
  endif()
  math(EXPR next "${d} + 1")
  set_property(GLOBAL PROPERTY QUAD_NEXT_TEST_DOMAIN ${next})
  set(${out} ${d} PARENT_SCOPE)
endfunction()

include(GoogleTest)

# Unit tests of the pure libraries and the file I/O; one executable per idea.
function(quad_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${QUAD_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    QUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" QUAD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
endfunction()

quad_unit_test(test_quaternion SOURCES unit/test_quaternion.cc LIBS quad_math quad_plant)
quad_unit_test(test_plant SOURCES unit/test_plant.cc LIBS quad_plant)
quad_unit_test(test_rotors SOURCES unit/test_rotors.cc LIBS quad_plant)
quad_unit_test(test_environment SOURCES unit/test_environment.cc LIBS quad_plant)
quad_unit_test(test_trajectory SOURCES unit/test_trajectory.cc LIBS quad_trajectory)
quad_unit_test(test_observer SOURCES unit/test_observer.cc LIBS quad_observer quad_plant)
quad_unit_test(test_sensors SOURCES unit/test_sensors.cc LIBS quad_plant)
quad_unit_test(test_velocity_estimator SOURCES unit/test_velocity_estimator.cc
  LIBS quad_observer quad_plant)
quad_unit_test(test_position_controller SOURCES unit/test_position_controller.cc
  LIBS quad_position_controller)
quad_unit_test(test_attitude_controller SOURCES unit/test_attitude_controller.cc
  LIBS quad_attitude_controller quad_plant)
quad_unit_test(test_geometric_attitude SOURCES unit/test_geometric_attitude.cc
  LIBS quad_attitude_controller quad_plant)
quad_unit_test(test_controller_contract SOURCES unit/test_controller_contract.cc
  LIBS quad_loop)
quad_unit_test(test_closed_loop SOURCES unit/test_closed_loop.cc LIBS quad_metrics quad_scenario)
quad_unit_test(test_sensor_loop SOURCES unit/test_sensor_loop.cc LIBS quad_metrics quad_scenario)
quad_unit_test(test_scenario_loader SOURCES unit/test_scenario_loader.cc LIBS quad_scenario)
quad_unit_test(test_scenario_environment SOURCES unit/test_scenario_environment.cc LIBS quad_scenario)
quad_unit_test(test_scenario_laws SOURCES unit/test_scenario_laws.cc LIBS quad_scenario)
quad_unit_test(test_scenario_sensors SOURCES unit/test_scenario_sensors.cc LIBS quad_scenario)
quad_unit_test(test_recording SOURCES unit/test_recording.cc LIBS quad_recording)
quad_unit_test(test_mcap_writer SOURCES unit/test_mcap_writer.cc LIBS quad_mcap PkgConfig::ZSTD ZLIB::ZLIB)
quad_unit_test(test_replay_model SOURCES unit/test_replay_model.cc LIBS quad_replay)
quad_unit_test(test_mcap_reader SOURCES unit/test_mcap_reader.cc LIBS quad_mcap)
quad_unit_test(test_messages SOURCES unit/test_messages.cc LIBS quad_msgs quad_dds)
quad_unit_test(test_aggregation SOURCES unit/test_aggregation.cc LIBS quad_aggregation)
quad_unit_test(test_timeline SOURCES unit/test_timeline.cc LIBS quad_aggregation)
quad_unit_test(test_fleet_scene SOURCES unit/test_fleet_scene.cc LIBS quad_scene nlohmann_json::nlohmann_json)
quad_unit_test(test_foxglove_frames SOURCES unit/test_foxglove_frames.cc LIBS quad_foxglove)
target_include_directories(test_foxglove_frames PRIVATE ${PROJECT_SOURCE_DIR}/monitor/foxglove/src)
quad_unit_test(test_terminal_view SOURCES unit/test_terminal_view.cc LIBS quad_views)
quad_unit_test(test_dashboard_server SOURCES unit/test_dashboard_server.cc LIBS quad_web)
quad_unit_test(test_fault_request SOURCES unit/test_fault_request.cc LIBS quad_runtime)
quad_unit_test(test_record_flow SOURCES unit/test_record_flow.cc LIBS quad_roles)
# The role services: each process's decisions, without DDS.
quad_unit_test(test_plant_service SOURCES unit/test_plant_service.cc LIBS quad_roles)
quad_unit_test(test_loop_keeping SOURCES unit/test_loop_keeping.cc LIBS quad_roles)
quad_unit_test(test_failsafe_rotors SOURCES unit/test_failsafe_rotors.cc LIBS quad_roles)
quad_unit_test(test_observer_service SOURCES unit/test_observer_service.cc LIBS quad_roles)
quad_unit_test(test_position_service SOURCES unit/test_position_service.cc LIBS quad_roles)
quad_unit_test(test_attitude_service SOURCES unit/test_attitude_service.cc LIBS quad_roles)
quad_unit_test(test_recorder_service SOURCES unit/test_recorder_service.cc LIBS quad_recorder_service)
quad_unit_test(test_recorder_rules SOURCES unit/test_recorder_rules.cc LIBS quad_recorder_rules)
quad_unit_test(test_startup_gate SOURCES unit/test_startup_gate.cc LIBS quad_roles)
quad_unit_test(test_sample_assembler SOURCES unit/test_sample_assembler.cc LIBS quad_assembly)
quad_unit_test(test_link_fault SOURCES unit/test_link_fault.cc LIBS quad_faults)
quad_unit_test(test_failsafe SOURCES unit/test_failsafe.cc LIBS quad_plant)
quad_unit_test(test_observer_failsafe SOURCES unit/test_observer_failsafe.cc LIBS quad_observer quad_plant)
quad_unit_test(test_owner_arbiter SOURCES unit/test_owner_arbiter.cc LIBS quad_dds)
quad_unit_test(test_link_meter SOURCES unit/test_link_meter.cc LIBS quad_dds)
quad_unit_test(test_vehicle_slots SOURCES unit/test_vehicle_slots.cc LIBS quad_math)
quad_unit_test(test_input_guard SOURCES unit/test_input_guard.cc LIBS quad_input_guard)
quad_unit_test(test_sample_content SOURCES unit/test_sample_content.cc LIBS quad_dds)
quad_unit_test(test_host_links SOURCES unit/test_host_links.cc LIBS quad_aggregation)
quad_unit_test(test_deployment SOURCES unit/test_deployment.cc LIBS quad_deployment)
# The launcher: its plan, its options, its supervision (with real /bin/sh children).
quad_unit_test(test_plan SOURCES unit/test_plan.cc LIBS quad_launcher)
quad_unit_test(test_launch_options SOURCES unit/test_launch_options.cc LIBS quad_launcher)
quad_unit_test(test_supervise SOURCES unit/test_supervise.cc LIBS quad_launcher)
quad_unit_test(test_run_folder SOURCES unit/test_run_folder.cc LIBS quad_launcher)
# Through a real participant (UDP on loopback): the loop topics' sample sets.
quad_unit_test(test_sample_sets SOURCES unit/test_sample_sets.cc LIBS quad_runtime)
quad_unit_test(test_batch_cdr SOURCES unit/test_batch_cdr.cc LIBS quad_dds)
quad_unit_test(test_record_batcher SOURCES unit/test_record_batcher.cc LIBS quad_runtime)
quad_unit_test(test_reader_renew SOURCES unit/test_reader_renew.cc LIBS quad_runtime)
quad_unit_test(test_participant_shm SOURCES unit/test_participant_shm.cc LIBS quad_dds)
quad_unit_test(test_shm_first_udp SOURCES unit/test_shm_first_udp.cc LIBS quad_dds)
quad_unit_test(test_status SOURCES unit/test_status.cc LIBS quad_runtime)
quad_unit_test(test_teardown SOURCES unit/test_teardown.cc LIBS quad_process_base)
quad_unit_test(test_stall_watch SOURCES unit/test_stall_watch.cc LIBS quad_dds)
quad_unit_test(test_qos_profiles SOURCES unit/test_qos_profiles.cc LIBS fastrtps fastcdr)

# The pure libraries include Eigen, std, each other and one Boost.Random header only.
string(REPLACE ";" "|" pure_dirs "${QUAD_PURE_DIRS}")
add_test(NAME pure_libraries_include_only_math
  COMMAND ${CMAKE_COMMAND} "-DDIRS=${pure_dirs}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pure_includes.cmake)
set_tests_properties(pure_libraries_include_only_math PROPERTIES LABELS unit)

# The layer check refuses a dependency that points up, and accepts one that points down.
foreach(upward ON OFF)
  add_test(NAME layer_check_upward_${upward}
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/layers_fixture
            -B ${CMAKE_CURRENT_BINARY_DIR}/layers_fixture_${upward} -DUPWARD=${upward})
endforeach()
set_tests_properties(layer_check_upward_ON PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "low \\(layer 0, base\\) depends on high \\(layer 1, top\\): a dependency that points up")
set_tests_properties(layer_check_upward_OFF PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "library layers: 2 libraries, no dependency points up")
# The folder check refuses a file that includes a header of a folder after its own.
foreach(upward ON OFF)
  add_test(NAME folder_check_upward_${upward}
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/layers_fixture
            -B ${CMAKE_CURRENT_BINARY_DIR}/folders_fixture_${upward} -DFOLDER_UPWARD=${upward})
endforeach()
set_tests_properties(folder_check_upward_ON PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "low/src/a.cc \\(in low\\) includes quad/high/b.h of high, a folder after it")
set_tests_properties(folder_check_upward_OFF PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "folder order: 2 folders, 3 files, no include points up")

# Every tracked file speaks of the product, not of how it was made (dates, commits, commands;
# upstream reports as owner/repo#N); the check itself flags the two planted lines of its probe
# and keeps the two others.
add_test(NAME repository_speaks_of_the_product
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_product_words.py ${PROJECT_SOURCE_DIR})
# The probe is written here, its words put together, so that no tracked file holds them.
set(s "sess")
set(i "iss")
set(n "n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/product_words_probe.txt
  "The probe of check_product_words.py's own test: lines it must flag and lines it must not.\n"
  "flag: measured in ${s}ion 21 on the guest\n"
  "flag: the target of ${i}ue 18, see the ${n}otes\n"
  "keep: the upstream report eProsima/Fast-DDS#6535 and a ${s}ion key derivation\n"
  "keep: 2026-12-24, commit 238542b, deploy/bench_scale.sh\n")
add_test(NAME product_words_check_flags_its_probe
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_product_words.py
          --text ${CMAKE_CURRENT_BINARY_DIR}/product_words_probe.txt)
set_tests_properties(product_words_check_flags_its_probe PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\\.txt:2: flag: measured[^\n]*\n[^\n]*\\.txt:3: flag: the target"
  FAIL_REGULAR_EXPRESSION "keep:")
set_tests_properties(repository_speaks_of_the_product PROPERTIES LABELS unit)

# A program's main parses its options and wires a class that decides: every *_main.cc at most
# 120 lines; the check fails on a fixture's 121-line main.
add_test(NAME mains_are_short
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_mains.py ${PROJECT_SOURCE_DIR} 120)
string(REPEAT "//\n" 121 long_main)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mains_fixture/long_main.cc "${long_main}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mains_fixture/short_main.cc "int main() {}\n")
add_test(NAME mains_check_flags_a_long_main
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_mains.py ${CMAKE_CURRENT_BINARY_DIR}/mains_fixture 120)
set_tests_properties(mains_check_flags_a_long_main PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "long_main.cc: 121 lines \\(at most 120\\)\n2 main file\\(s\\), 1 longer"
  FAIL_REGULAR_EXPRESSION "short_main")
set_tests_properties(mains_are_short PROPERTIES LABELS unit)

# The bench's arithmetic (deploy/bench_scale.py) on made-up status files: miss share, limits,
# throughput, CPU and memory.
add_test(NAME bench_scale_reads_status_files
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bench_scale.py)
set_tests_properties(bench_scale_reads_status_files PROPERTIES LABELS unit)

# The real-time test's deadline check (tests/tools/check_deadline_misses.py), on made-up
# status files: which misses a machine stall explains and which it does not.
add_test(NAME deadline_misses_matched_with_stalls
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_check_deadline_misses.py)
set_tests_properties(deadline_misses_matched_with_stalls PROPERTIES LABELS unit)

# The programs, end to end: reference run, figures, bad input.
add_subdirectory(programs)

# Benchmarks (run by hand or by deploy/bench.sh, never as a timed test).
add_subdirectory(bench)

# Test tools: real DDS participants that observe a run.
add_executable(dds_probe tools/dds_probe.cc)
target_link_libraries(dds_probe PRIVATE fastrtps fastcdr CLI11::CLI11 quad_cli)
target_compile_options(dds_probe PRIVATE ${QUAD_WARNINGS})

# Multi-process tests over DDS: each on its own domain id, cleaning up after itself.
add_subdirectory(integration)

# The libFuzzer targets (tests/fuzz), built apart with clang by deploy/fuzz.sh build (setup.sh
# test does it first), each run 20 s on its corpus: a crash, a leak, an uncaught exception or
# a slow input fails; a missing fuzz build fails too.
foreach(t scenario deployment measurement estimate setpoint actuator mission)
  add_test(NAME fuzz_${t} COMMAND ${PROJECT_SOURCE_DIR}/deploy/fuzz.sh run ${t} 20)
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 120
                       ENVIRONMENT "FUZZ_BUILD_DIR=${PROJECT_BINARY_DIR}-fuzz")
endforeach()

# Interoperability: a reader written with Eclipse Cyclone DDS (Debian's cyclonedds-dev, types
# by its idlc from idl/Quad.idl) joins a run by its partition (test_cyclone_reader).
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET quad_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/Quad.idl)
add_executable(cyclone_truth interop/cyclone_truth.c)
target_link_libraries(cyclone_truth PRIVATE quad_cyclone_types CycloneDDS::ddsc)
