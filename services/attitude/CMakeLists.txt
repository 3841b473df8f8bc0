quad_process(quad_attitude SOURCES attitude_main.cc)
