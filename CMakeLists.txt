cmake_minimum_required(VERSION 3.22)
project(quad_dds VERSION 0.1.0 LANGUAGES C CXX)

# Release by default (the compute-floor figures assume it).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
option(QUAD_WERROR "Treat warnings in project code as errors" OFF)
# libFuzzer targets (tests/fuzz): a build of their own with clang and sanitizers, made by
# deploy/fuzz.sh; the main build's tests run them from there.
option(QUAD_FUZZ "Build the libFuzzer targets (clang; see deploy/fuzz.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED CONFIG)  # header-only: Boost.Random's normal distribution
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# The tests and benchmarks (tests/): deploy/setup.sh run builds without them, so that a
# machine that only flies needs none of the test-only packages.
option(QUAD_BUILD_TESTS "build the tests and benchmarks (tests/)" ON)
if(QUAD_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
find_package(ZLIB REQUIRED)  # CRC-32 of the MCAP recordings
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # MCAP chunk compression
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(GNUPLOT gnuplot REQUIRED)

# Warnings for project code (generated code is compiled without them).
set(QUAD_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion)
if(QUAD_WERROR)
  list(APPEND QUAD_WARNINGS -Werror)
endif()

# Pure control/estimation libraries: Eigen and std only (and Boost.Random's normal distribution
# in the plant), no DDS, no I/O. A pure library may depend only on Eigen, Boost's headers and
# other pure libraries; tests/check_pure_includes.cmake also checks
# every #include of their sources.
set(QUAD_PURE_TARGETS "" CACHE INTERNAL "")
set(QUAD_PURE_DIRS "" CACHE INTERNAL "")
function(quad_pure_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  foreach(dep IN LISTS ARG_DEPS)
    if(NOT dep IN_LIST QUAD_PURE_TARGETS)
      message(FATAL_ERROR "pure library ${name} may not depend on ${dep} (not a pure library)")
    endif()
  endforeach()
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen Boost::headers ${ARG_DEPS})
  target_compile_options(${name} PRIVATE ${QUAD_WARNINGS})
  set(QUAD_PURE_TARGETS ${QUAD_PURE_TARGETS} ${name} CACHE INTERNAL "")
  set(QUAD_PURE_DIRS ${QUAD_PURE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
endfunction()

# Layers: a library may depend only on libraries of its own layer or below (docs/design.md,
# "Layers"); every library declares its layer below, and the configure fails otherwise.
include(tests/check_layers.cmake)

# A library or program that does I/O (files, DDS, logging).
function(quad_io_target name)
  target_compile_options(${name} PRIVATE ${QUAD_WARNINGS})
endfunction()

# The folders in their one order (docs/design.md, "The map"): each includes only folders
# before it, here and in each folder's own add_subdirectory() lines (quad_check_folders below).
add_subdirectory(idl)       # the messages (fastddsgen)
add_subdirectory(core)      # the math and the control laws (pure)
add_subdirectory(plant)     # the vehicle's physics (pure)
add_subdirectory(services)  # loop, scenario, role services, DDS, the role processes
add_subdirectory(monitor)   # metrics, aggregation, recording, the recorder, replay
add_subdirectory(deploy)    # the reference runner, the launcher, quadctl
include(deploy/package.cmake)  # install() and the Debian package

quad_layer(0 quad_math)
quad_layer(1 quad_plant quad_trajectory quad_observer quad_position_controller
  quad_attitude_controller quad_faults quad_input_guard)
quad_layer(2 quad_loop quad_metrics quad_assembly quad_link_health quad_aggregation)
quad_layer(3 quad_roles quad_recorder_service)
quad_layer(4 quad_cli quad_yaml_field quad_scenario quad_deployment quad_recording quad_mcap
  quad_views quad_web quad_scene quad_foxglove quad_msgs quad_process_base)
quad_layer(5 quad_codec quad_dds quad_mcap_recording quad_run_folder)
quad_layer(6 quad_runtime quad_launcher quad_replay quad_recorder_rules)
quad_check_layers(NAMES math models loop roles files communication processes
  EXCLUDE_DIRS ${PROJECT_SOURCE_DIR}/tests)
quad_folder_order(folder_order)
quad_check_folders(ROOT ${PROJECT_SOURCE_DIR} ORDER ${folder_order})

enable_testing()
if(QUAD_BUILD_TESTS)
  add_subdirectory(tests)
  if(QUAD_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
