quad_pure_library(quad_metrics SOURCES src/metrics.cc DEPS quad_math quad_loop)
