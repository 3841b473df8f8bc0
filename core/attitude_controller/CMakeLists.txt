quad_pure_library(quad_attitude_controller SOURCES src/attitude_controller.cc src/geometric_attitude.cc src/attitude_law.cc DEPS quad_math)
