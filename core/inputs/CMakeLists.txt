# What a service refuses of its input samples before it uses them (quad/inputs/input_guard.h),
# and the health of each input link as its reader sees it (quad/inputs/link_health.h: rate,
# age, latency, losses, DDS events), measured at the receiving services and reported to the
# monitor, which aggregates it with the errors.
quad_pure_library(quad_input_guard SOURCES src/input_guard.cc DEPS quad_math)
quad_pure_library(quad_link_health SOURCES src/link_health.cc DEPS quad_input_guard)
