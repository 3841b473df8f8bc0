quad_process(quad_position SOURCES position_main.cc)
