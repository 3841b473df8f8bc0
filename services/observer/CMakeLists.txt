quad_process(quad_observer SOURCES observer_main.cc)
