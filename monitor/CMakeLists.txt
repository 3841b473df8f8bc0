add_subdirectory(metrics)
add_subdirectory(recording)
configure_file(figures/quad_figures.sh ${CMAKE_BINARY_DIR}/bin/quad_figures COPYONLY)
configure_file(figures/figures.gp ${CMAKE_BINARY_DIR}/bin/figures.gp COPYONLY)
