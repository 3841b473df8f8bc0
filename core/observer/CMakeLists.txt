quad_pure_library(quad_observer SOURCES src/observer.cc src/velocity_estimator.cc DEPS quad_math)
