# The launcher's pieces (options, plan, children, supervision, hosts, the coordinator), apart
# from its main so that the tests reach them.
add_library(quad_launcher STATIC launch_options.cc coordinator.cc children.cc fault_service.cc
            plan.cc deploy_host.cc supervise.cc verdict.cc)
target_include_directories(quad_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quad_launcher PUBLIC quad_runtime quad_deployment quad_recording quad_run_folder)
quad_io_target(quad_launcher)
quad_process(quad_launch SOURCES launch_main.cc launch_run.cc run_end.cc LIBS quad_launcher quad_web)
