# The recorder's rules that need no DDS (recorder_rules.h: run.mcap's times, the silence
# warning), tested without a participant.
add_library(quad_recorder_rules STATIC recorder_rules.cc)
target_include_directories(quad_recorder_rules PUBLIC .)
target_link_libraries(quad_recorder_rules PUBLIC quad_roles quad_mcap_recording)
quad_io_target(quad_recorder_rules)

quad_process(quad_recorder SOURCES recorder_main.cc recorder.cc recorder_outputs.cc
  recorder_setup.cc fault_desk.cc foxglove_tap.cc scene_feed.cc
  LIBS quad_recorder_rules quad_recorder_service quad_recording quad_mcap_recording quad_assembly
       quad_views quad_web quad_foxglove quad_scene quad_deployment)
# nlohmann-json's accessors, inlined into the tap, trip GCC 12's -Wnull-dereference.
set_source_files_properties(foxglove_tap.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
