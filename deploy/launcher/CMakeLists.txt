quad_process(quad_launch SOURCES launch_main.cc children.cc fault_service.cc)
