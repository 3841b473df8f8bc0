# quad/monitor/mcap_writer.h, mcap_reader.h: MCAP files (chunked, zstd or lz4, indexed,
# CRC-checked), written and read back.
add_library(quad_mcap STATIC src/mcap_writer.cc src/mcap_reader.cc)
target_include_directories(quad_mcap PUBLIC include)
target_link_libraries(quad_mcap PUBLIC quad_recording PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)
quad_io_target(quad_mcap)
