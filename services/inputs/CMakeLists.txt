# What a service refuses of its input samples before it uses them (quad/inputs/input_guard.h).
quad_pure_library(quad_input_guard SOURCES src/input_guard.cc DEPS quad_math)
