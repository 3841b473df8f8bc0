# The single-process composition of one vehicle's loop (pure).
quad_pure_library(quad_loop SOURCES src/vehicle_loop.cc
  DEPS quad_math quad_plant quad_observer quad_position_controller quad_attitude_controller
       quad_trajectory quad_faults)
