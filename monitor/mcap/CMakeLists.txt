# MCAP files: the writer and reader (quad_mcap), and a run's recording and playback through the
# samples' codec (quad_mcap_recording: the channels, schemas and CDR of run.mcap; no
# participant, so the reference runner records without DDS).
add_library(quad_mcap STATIC src/mcap_writer.cc src/mcap_reader.cc)
target_include_directories(quad_mcap PUBLIC include)
target_link_libraries(quad_mcap PUBLIC quad_recording PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)
quad_io_target(quad_mcap)

add_library(quad_mcap_recording STATIC src/mcap_recording.cc src/mcap_playback.cc src/link_row.cc)
target_include_directories(quad_mcap_recording PUBLIC include)
target_link_libraries(quad_mcap_recording PUBLIC quad_mcap quad_codec quad_assembly fastcdr)
quad_io_target(quad_mcap_recording)
