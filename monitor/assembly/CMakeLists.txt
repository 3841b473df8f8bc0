quad_pure_library(quad_assembly SOURCES src/sample_assembler.cc DEPS quad_loop)
