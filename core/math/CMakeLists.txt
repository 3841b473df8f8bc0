quad_pure_library(quad_math SOURCES src/quaternion.cc src/checks.cc)
