quad_pure_library(quad_aggregation
  SOURCES src/signal_window.cc src/fleet_monitor.cc src/series_buffer.cc src/host_links.cc
    src/timeline.cc
  DEPS quad_metrics quad_loop quad_link_health)
