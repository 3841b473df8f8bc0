quad_pure_library(quad_plant SOURCES src/rigid_body.cc src/failsafe.cc src/crash.cc DEPS quad_math)
