# Formatting for the monitor's views (text it prints; so not a pure library: it uses snprintf).
# No DDS, no I/O of its own.
add_library(quad_views STATIC src/terminal_view.cc)
target_include_directories(quad_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quad_views PUBLIC quad_aggregation)
target_compile_options(quad_views PRIVATE ${QUAD_WARNINGS})
