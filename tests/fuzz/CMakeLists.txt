# libFuzzer targets: the scenario and deployment loaders, and each loop message as its
# receiving process handles it. Built by deploy/fuzz.sh (clang, AddressSanitizer and
# UndefinedBehaviorSanitizer on all project code); run from the main build's test suite for a
# bounded time each, on the corpora in tests/fuzz/corpus/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUAD_FUZZ needs clang (libFuzzer): configure with CXX=clang++ (deploy/fuzz.sh does)")
endif()
set(QUAD_FUZZ_TARGETS scenario deployment measurement estimate setpoint actuator mission)
foreach(t IN LISTS QUAD_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cc)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE quad_scenario)
target_link_libraries(fuzz_deployment PRIVATE quad_deployment)
foreach(t measurement estimate setpoint actuator mission)
  target_link_libraries(fuzz_${t} PRIVATE quad_dds quad_msgs)
endforeach()
# Typical samples of each message type, serialised as on the wire: the seed corpora.
add_executable(fuzz_make_seeds make_seeds.cc)
target_link_libraries(fuzz_make_seeds PRIVATE quad_dds quad_msgs)
add_custom_target(fuzz_all DEPENDS fuzz_make_seeds)
foreach(t IN LISTS QUAD_FUZZ_TARGETS)
  add_dependencies(fuzz_all fuzz_${t})
endforeach()
