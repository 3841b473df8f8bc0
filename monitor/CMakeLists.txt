# The monitor: metrics and assembly of the samples (pure), aggregation, recording (CSV, MCAP,
# MCAP record and playback), the recorder's decisions (pure), the views, and its programs.
add_subdirectory(metrics)      # per-vehicle errors (pure)
add_subdirectory(assembly)     # a step's samples put together (pure)
add_subdirectory(aggregation)  # the fleet's live figures (pure)
add_subdirectory(recording)    # CSV and line files
add_subdirectory(mcap)         # MCAP writer and reader, record and playback
add_subdirectory(service)      # the recorder's decisions (pure)
add_subdirectory(views)        # the terminal table
add_subdirectory(web)          # the dashboard
add_subdirectory(scene)        # the fleet's 3D scene for Foxglove
add_subdirectory(foxglove)     # the Foxglove WebSocket server
add_subdirectory(recorder)     # quad_recorder
add_subdirectory(export)       # quad_mcap_csv
add_subdirectory(replay)       # quad_replay
set(QUAD_FIGURES_VERSION "${PROJECT_NAME} ${PROJECT_VERSION}")
configure_file(figures/quad_figures.sh ${CMAKE_BINARY_DIR}/bin/quad_figures @ONLY)
configure_file(figures/figures.gp ${CMAKE_BINARY_DIR}/bin/figures.gp COPYONLY)
configure_file(figures/link_figure.py ${CMAKE_BINARY_DIR}/bin/link_figure.py COPYONLY)
