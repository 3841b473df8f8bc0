quad_pure_library(quad_views SOURCES src/terminal_view.cc DEPS quad_aggregation)
