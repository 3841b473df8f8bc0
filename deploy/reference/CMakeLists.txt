# The reference runner: one process, no DDS (it links no participant code).
add_executable(quad_reference reference_main.cc reference_run.cc)
target_link_libraries(quad_reference PRIVATE quad_scenario quad_recording quad_mcap_recording
                      quad_process_base quad_cli quad_run_folder CLI11::CLI11 spdlog::spdlog)
quad_io_target(quad_reference)
