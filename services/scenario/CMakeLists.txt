# The checked YAML reading both loaders share (src/field.h).
add_library(quad_yaml_field STATIC src/field.cc)
target_include_directories(quad_yaml_field PUBLIC include)
target_link_libraries(quad_yaml_field PUBLIC quad_loop yaml-cpp)
quad_io_target(quad_yaml_field)
add_library(quad_scenario STATIC src/scenario_loader.cc src/scenario_faults.cc src/scenario_environment.cc src/scenario_laws.cc src/scenario_sensors.cc)
target_include_directories(quad_scenario PUBLIC include)
target_link_libraries(quad_scenario PUBLIC quad_loop PRIVATE yaml-cpp quad_yaml_field)
quad_io_target(quad_scenario)
# Deployment files (which host runs which processes): the launcher's and the recorder's.
add_library(quad_deployment STATIC src/deployment.cc)
target_include_directories(quad_deployment PUBLIC include)
target_link_libraries(quad_deployment PRIVATE yaml-cpp quad_yaml_field)
quad_io_target(quad_deployment)
