# The fleet's 3D scene for Foxglove (fleet_scene.h): JSON messages against the JSON Schemas in
# schemas/ (also the recorder's per-vehicle errors), which are compiled in (read at configure
# time; an edit configures again).
set(scene_schemas foxglove.FrameTransform foxglove.SceneUpdate quad.SampleErrors)
foreach(s IN LISTS scene_schemas)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/schemas/${s}.json)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(REPLACE "." "_" var ${s})
  set(${var}_bytes "${bytes}")
endforeach()
configure_file(src/schemas.cc.in ${CMAKE_CURRENT_BINARY_DIR}/scene_schemas.cc @ONLY)
add_library(quad_scene STATIC src/fleet_scene.cc ${CMAKE_CURRENT_BINARY_DIR}/scene_schemas.cc)
target_include_directories(quad_scene PUBLIC include)
target_link_libraries(quad_scene PUBLIC quad_trajectory PRIVATE nlohmann_json::nlohmann_json)
quad_io_target(quad_scene)
