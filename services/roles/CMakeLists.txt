# The role services (pure): each role's decisions (ordering, inboxes, the failsafe, the
# stale-input rule, flow control), samples and time in, samples and events out. The processes
# wire them to DDS.
quad_pure_library(quad_roles
  SOURCES src/samples.cc src/plant_service.cc src/observer_service.cc src/position_service.cc
          src/attitude_service.cc src/latency_histogram.cc src/loop_keeping.cc
  DEPS quad_loop quad_plant quad_observer quad_position_controller quad_attitude_controller
       quad_trajectory)
