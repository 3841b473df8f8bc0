add_executable(quad_reference reference_main.cc)
target_link_libraries(quad_reference PRIVATE quad_scenario quad_recording quad_dds CLI11::CLI11 quad_cli
                      spdlog::spdlog)
quad_io_target(quad_reference)
