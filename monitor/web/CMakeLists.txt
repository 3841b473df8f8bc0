# The web dashboard: JSON of the aggregation, an HTTP server (cpp-httplib: Debian's
# libcpp-httplib-dev, a shared library found by pkg-config), the page and its script (copied
# beside the executables, bin/web/; installed in share/quad-dds/web), Chart.js from Debian's libjs-chart.js at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # the write token: RAND_bytes, CRYPTO_memcmp
add_library(quad_web STATIC src/dashboard_json.cc src/timeline_json.cc src/dashboard_server.cc
  src/dashboard_token.cc)
target_include_directories(quad_web PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quad_web PUBLIC quad_aggregation nlohmann_json::nlohmann_json Threads::Threads spdlog::spdlog
  PRIVATE PkgConfig::HTTPLIB OpenSSL::Crypto quad_recording)
target_compile_options(quad_web PRIVATE ${QUAD_WARNINGS})
# The page's files (DashboardServer::page_files), installed by deploy/package.cmake too.
set(QUAD_WEB_FILES index.html charts.js app.js focus.js faults.js replay.js CACHE INTERNAL "")
foreach(f ${QUAD_WEB_FILES})
  configure_file(static/${f} ${CMAKE_BINARY_DIR}/bin/web/${f} COPYONLY)
endforeach()
