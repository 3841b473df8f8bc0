# DDS only: the participant and its transports, typed endpoints, link reports, fault
# following (quad_dds), and the codec between the role services' samples and the IDL types
# (quad_codec: no participant; the MCAP recording uses it too).
add_library(quad_codec STATIC src/codec.cc)
target_include_directories(quad_codec PUBLIC include)
target_link_libraries(quad_codec PUBLIC quad_msgs quad_roles quad_loop)
quad_io_target(quad_codec)

add_library(quad_dds STATIC src/participant.cc src/node.cc src/endpoint.cc src/clock.cc
  src/link_report.cc src/fault_follow.cc src/lossy_transport.cc src/shm_first_udp.cc)
target_include_directories(quad_dds PUBLIC include)
target_link_libraries(quad_dds PUBLIC quad_codec quad_process_base quad_link_health quad_faults
                      quad_math fastrtps fastcdr spdlog::spdlog nlohmann_json::nlohmann_json)
quad_io_target(quad_dds)
