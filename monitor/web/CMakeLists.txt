# The web dashboard: JSON of the aggregation, an HTTP server (cpp-httplib: Debian's
# libcpp-httplib-dev, a shared library found by pkg-config), the page and its script (copied
# beside the executables, bin/web/; installed in share/quad-dds/web), Chart.js from Debian's libjs-chart.js at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
add_library(quad_web STATIC src/dashboard_json.cc src/dashboard_server.cc)
target_include_directories(quad_web PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quad_web PUBLIC quad_aggregation nlohmann_json::nlohmann_json Threads::Threads spdlog::spdlog
  PRIVATE PkgConfig::HTTPLIB)
target_compile_options(quad_web PRIVATE ${QUAD_WARNINGS})
foreach(f index.html app.js)
  configure_file(static/${f} ${CMAKE_BINARY_DIR}/bin/web/${f} COPYONLY)
endforeach()
