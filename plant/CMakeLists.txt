quad_pure_library(quad_plant SOURCES src/rigid_body.cc src/failsafe.cc DEPS quad_math)
