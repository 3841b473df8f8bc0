quad_pure_library(quad_observer SOURCES src/observer.cc DEPS quad_math)
