# The Foxglove WebSocket server (foxglove_server.h): websocketpp (Debian's libwebsocketpp-dev,
# header-only) over Boost.Asio (header-only in Boost 1.74), nlohmann-json for the protocol's
# text frames.
find_package(Threads REQUIRED)
find_package(websocketpp REQUIRED)
add_library(quad_foxglove STATIC src/foxglove_server.cc src/frames.cc)
target_include_directories(quad_foxglove PUBLIC include)
target_link_libraries(quad_foxglove PUBLIC Threads::Threads
  PRIVATE websocketpp::websocketpp nlohmann_json::nlohmann_json)
# Boost.Asio's scheduler, inlined here, trips GCC 12's -Wnull-dereference (in its headers).
target_compile_options(quad_foxglove PRIVATE ${QUAD_WARNINGS} -Wno-null-dereference)
