# DDS plumbing shared by the process wrappers: participant, typed endpoints, message codec,
# common options. Not pure (DDS, logging).
add_library(quad_dds STATIC src/participant.cc src/node.cc src/link_report.cc src/fault_follow.cc src/lossy_transport.cc src/codec.cc src/service.cc src/status.cc src/teardown.cc src/mcap_recording.cc src/mcap_playback.cc src/fault_request.cc src/process_log.cc)
target_include_directories(quad_dds PUBLIC include)
target_link_libraries(quad_dds PUBLIC quad_msgs quad_mcap quad_assembly quad_roles quad_loop quad_scenario quad_link_health quad_faults fastrtps fastcdr
                      spdlog::spdlog CLI11::CLI11 quad_cli nlohmann_json::nlohmann_json)
quad_io_target(quad_dds)
# The installed data folder (QoS, web page) as seen from the installed programs' folder:
# data_dir() in quad/dds/service.h looks there when no quad_qos.xml is beside the program.
include(GNUInstallDirs)
file(RELATIVE_PATH quad_data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/quad-dds)
target_compile_definitions(quad_dds PRIVATE QUAD_DATA_FROM_BIN="${quad_data_from_bin}")
configure_file(${PROJECT_SOURCE_DIR}/deploy/qos/quad_qos.xml ${CMAKE_BINARY_DIR}/bin/quad_qos.xml
               COPYONLY)

# A process wrapper: one executable, thin, over the pure libraries and quad_dds. The target is
# <name>_process (the pure library may carry the plain name); the executable is <name>.
function(quad_process name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_process ${ARG_SOURCES})
  set_target_properties(${name}_process PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${name}_process PRIVATE quad_dds ${ARG_LIBS})
  quad_io_target(${name}_process)
endfunction()
