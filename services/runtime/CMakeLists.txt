# What every role process shares over DDS: the common options and signals (service.h), the
# status file (status.h), start-up, the main loop and its tail, the record feeds, fault
# requests. Not pure (DDS, files, logging).
add_library(quad_runtime STATIC src/service.cc src/status.cc src/fault_request.cc)
target_include_directories(quad_runtime PUBLIC include)
target_link_libraries(quad_runtime PUBLIC quad_dds quad_scenario quad_cli CLI11::CLI11)
quad_io_target(quad_runtime)
# The installed data folder (QoS, web page) as seen from the installed programs' folder:
# data_dir() in quad/runtime/service.h looks there when no quad_qos.xml is beside the program.
include(GNUInstallDirs)
file(RELATIVE_PATH quad_data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/quad-dds)
target_compile_definitions(quad_runtime PRIVATE QUAD_DATA_FROM_BIN="${quad_data_from_bin}")
configure_file(${PROJECT_SOURCE_DIR}/deploy/qos/quad_qos.xml ${CMAKE_BINARY_DIR}/bin/quad_qos.xml
               COPYONLY)


# A process wrapper: one executable, thin, over the pure libraries and quad_runtime. The target
# is <name>_process (the pure library may carry the plain name); the executable is <name>.
function(quad_process name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_process ${ARG_SOURCES})
  set_target_properties(${name}_process PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${name}_process PRIVATE quad_runtime ${ARG_LIBS})
  quad_io_target(${name}_process)
endfunction()
