# The recorder role (pure): assembly of the recorded steps, their summary, flow control.
quad_pure_library(quad_recorder_service SOURCES src/recorder_service.cc
  DEPS quad_roles quad_assembly quad_metrics)
