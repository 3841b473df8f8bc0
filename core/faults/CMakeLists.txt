quad_pure_library(quad_faults SOURCES src/link_fault.cc)
