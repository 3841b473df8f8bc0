add_library(quad_recording STATIC src/recording.cc src/line_file.cc src/links_csv.cc)
target_include_directories(quad_recording PUBLIC include)
target_link_libraries(quad_recording PUBLIC quad_metrics nlohmann_json::nlohmann_json)
quad_io_target(quad_recording)

# The folder a run owns (run_folder.h): its lock, the empty check, --force on a run's folder
# only; no DDS (quad_reference takes it too).
add_library(quad_run_folder STATIC src/run_folder.cc)
target_include_directories(quad_run_folder PUBLIC include)
target_link_libraries(quad_run_folder PUBLIC quad_cli)
quad_io_target(quad_run_folder)
