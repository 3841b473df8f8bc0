# Pure libraries (Eigen and std only, no I/O). The loop composition, the scenario loader and the
# reference runner need the plant too, so the top level adds them after plant/.
add_subdirectory(common)
add_subdirectory(trajectory)
add_subdirectory(observer)
add_subdirectory(position_controller)
add_subdirectory(attitude_controller)
add_subdirectory(faults)
add_subdirectory(inputs)
