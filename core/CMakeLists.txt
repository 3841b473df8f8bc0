# The math and the control laws: pure libraries (Eigen and std only, no I/O), each a folder,
# in the order they build on each other.
add_subdirectory(math)                 # quaternions, checks, per-vehicle slots
add_subdirectory(trajectory)           # the references, eq. (36)
add_subdirectory(faults)               # link faults (delay, loss, bursts)
add_subdirectory(inputs)               # input guard, link health
add_subdirectory(observer)             # Luenberger observer, eq. (4); velocity sources
add_subdirectory(position_controller)  # position loop, eqs. (7)-(11)
add_subdirectory(attitude_controller)  # attitude laws, eqs. (13)-(19); geometric
