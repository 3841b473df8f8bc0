quad_process(quadctl SOURCES quadctl_main.cc fault_command.cc inject.cc)
