quad_pure_library(quad_position_controller SOURCES src/position_controller.cc
  DEPS quad_math quad_observer quad_trajectory)
