# A process's plumbing that needs no DDS: its log set-up (spdlog, Fast DDS's log into ours) and
# its teardown (signals, the last word before exit). The reference runner links it alone.
add_library(quad_process_base STATIC src/process_log.cc src/teardown.cc)
target_include_directories(quad_process_base PUBLIC include)
target_link_libraries(quad_process_base PUBLIC quad_cli spdlog::spdlog fastrtps)
quad_io_target(quad_process_base)
