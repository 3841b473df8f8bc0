quad_pure_library(quad_trajectory SOURCES src/trajectory.cc DEPS quad_math)
