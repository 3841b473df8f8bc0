add_library(quad_scenario STATIC src/scenario_loader.cc src/scenario_faults.cc)
target_include_directories(quad_scenario PUBLIC include)
target_link_libraries(quad_scenario PUBLIC quad_loop PRIVATE yaml-cpp)
quad_io_target(quad_scenario)
