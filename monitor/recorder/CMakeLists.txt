quad_process(quad_recorder SOURCES recorder_main.cc LIBS quad_recording quad_assembly quad_views quad_web)
