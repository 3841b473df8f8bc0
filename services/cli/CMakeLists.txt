# quad/cli/cli.h: the command-line conventions of every program (version, exit status 2).
# The version is the project's and the commit the build was configured from.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                OUTPUT_VARIABLE QUAD_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR QUAD_GIT_COMMIT STREQUAL "")
  set(QUAD_GIT_COMMIT "not from git")
endif()
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/quad/cli/version.h @ONLY)
add_library(quad_cli INTERFACE)
target_include_directories(quad_cli INTERFACE include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(quad_cli INTERFACE CLI11::CLI11)
