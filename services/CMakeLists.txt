# One vehicle's loop, its scenario, the role services' decisions, then the distributed system:
# process plumbing, DDS, the role processes' runtime, and one thin process per role. Each
# folder includes only those above it in this list.
add_subdirectory(loop)      # one vehicle's loop in one process (pure)
add_subdirectory(scenario)  # scenario and deployment files (yaml-cpp)
add_subdirectory(roles)     # each role's decisions (pure)
add_subdirectory(cli)       # command-line conventions (header only)
add_subdirectory(process)   # a process's logging and teardown (no DDS)
add_subdirectory(dds)       # participant, endpoints, the samples' codec
add_subdirectory(runtime)   # the role processes' options, status, start-up, main loop
add_subdirectory(plant)     # quad_plant
add_subdirectory(observer)  # quad_observer
add_subdirectory(position)  # quad_position
add_subdirectory(attitude)  # quad_attitude
