# Link health (what a reader sees of its input: rate, age, latency, losses, DDS events) is
# measured at the receiving services (quad_dds links it) and reported to the monitor, which
# aggregates it with the errors.
quad_pure_library(quad_link_health SOURCES src/link_health.cc DEPS quad_input_guard)
quad_pure_library(quad_aggregation
  SOURCES src/signal_window.cc src/fleet_monitor.cc src/series_buffer.cc src/host_links.cc
    src/timeline.cc
  DEPS quad_metrics quad_loop quad_link_health)
