# quad_replay: a finished run's run.mcap in the dashboard (replay_model.h: the monitor's
# aggregation fed with the run up to a time cursor).
add_library(quad_replay STATIC replay_model.cc)
target_include_directories(quad_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quad_replay PUBLIC quad_aggregation quad_recording quad_mcap_recording quad_runtime
                      nlohmann_json::nlohmann_json)
target_compile_options(quad_replay PRIVATE ${QUAD_WARNINGS})
quad_process(quad_replay SOURCES replay_main.cc LIBS quad_replay quad_web)
