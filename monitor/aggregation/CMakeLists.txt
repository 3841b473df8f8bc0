quad_pure_library(quad_aggregation
  SOURCES src/signal_window.cc src/link_health.cc src/fleet_monitor.cc src/series_buffer.cc
  DEPS quad_metrics quad_loop)
