quad_process(quadctl SOURCES quadctl_main.cc inject.cc)
