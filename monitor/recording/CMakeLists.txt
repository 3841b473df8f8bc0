add_library(quad_recording STATIC src/recording.cc src/line_file.cc src/links_csv.cc)
target_include_directories(quad_recording PUBLIC include)
target_link_libraries(quad_recording PUBLIC quad_metrics nlohmann_json::nlohmann_json)
quad_io_target(quad_recording)
