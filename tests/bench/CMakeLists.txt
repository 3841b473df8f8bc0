# The compute floor: the paper scenario in the reference loop, no I/O (Google Benchmark).
add_executable(bench_reference bench_reference.cc)
target_link_libraries(bench_reference PRIVATE quad_loop quad_scenario benchmark::benchmark)
target_compile_options(bench_reference PRIVATE ${QUAD_WARNINGS})
target_compile_definitions(bench_reference PRIVATE QUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The DDS hop floor (two processes), for deploy/bench_dds.py and deploy/bench_scale.py.
add_executable(dds_pingpong dds_pingpong.cc)
target_link_libraries(dds_pingpong PRIVATE quad_runtime)
target_compile_options(dds_pingpong PRIVATE ${QUAD_WARNINGS})

# The scheduler's share of a hop: two threads waking each other through a futex, for
# deploy/bench_scale.py and deploy/profile_lockstep.sh.
find_package(Threads REQUIRED)
add_executable(wake_pingpong wake_pingpong.cc)
target_link_libraries(wake_pingpong PRIVATE quad_cli Threads::Threads)
target_compile_options(wake_pingpong PRIVATE ${QUAD_WARNINGS})
