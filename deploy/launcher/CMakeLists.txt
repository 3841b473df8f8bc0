add_library(quad_deployment STATIC deployment.cc)
target_include_directories(quad_deployment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quad_deployment PRIVATE yaml-cpp)
quad_io_target(quad_deployment)
quad_process(quad_launch SOURCES launch_main.cc children.cc fault_service.cc plan.cc deploy_host.cc
             supervise.cc
             LIBS quad_deployment)
