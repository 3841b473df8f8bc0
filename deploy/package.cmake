# Installation into the usual layout, and the Debian package (CPack).
#   cmake --install build --prefix /opt/quad-dds      programs in bin/, data in share/quad-dds/
#   (cd build && cpack -G DEB)                        quad-dds_<version>_<arch>.deb
# Installed programs find their data from their own folder: PREFIX/bin/quad_plant reads
# PREFIX/share/quad-dds/quad_qos.xml (data_dir() in services/runtime/include/quad/runtime/service.h);
# quad_launch starts the role processes from its own folder. In a build tree the same files sit
# beside the programs in build/bin.
include(GNUInstallDirs)
set(quad_data ${CMAKE_INSTALL_DATADIR}/quad-dds)
set(quad_doc ${CMAKE_INSTALL_DATADIR}/doc/quad-dds)

install(TARGETS quad_plant_process quad_observer_process quad_position_process
        quad_attitude_process quad_recorder_process quad_launch_process quadctl_process
        quad_mcap_csv_process quad_replay_process quad_reference
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${CMAKE_BINARY_DIR}/bin/quad_figures DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/deploy/qos/quad_qos.xml DESTINATION ${quad_data})
list(TRANSFORM QUAD_WEB_FILES PREPEND ${PROJECT_SOURCE_DIR}/monitor/web/static/ OUTPUT_VARIABLE web_files)
install(FILES ${web_files} DESTINATION ${quad_data}/web)
# quad_figures looks for these beside itself, then in PREFIX/share/quad-dds/figures.
install(FILES ${PROJECT_SOURCE_DIR}/monitor/figures/figures.gp DESTINATION ${quad_data}/figures)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/monitor/figures/link_figure.py
        DESTINATION ${quad_data}/figures)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/scenarios/ DESTINATION ${quad_data}/scenarios
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/deployments/ DESTINATION ${quad_data}/deployments
        FILES_MATCHING PATTERN "*.yaml")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/make_security.sh
        DESTINATION ${quad_data}/security)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/security/roles.txt DESTINATION ${quad_data}/security)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/foxglove/layout.json DESTINATION ${quad_data}/foxglove)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${quad_doc})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${quad_doc}/docs)  # README links docs/
# The images README.md and docs/ show, at the same relative place (monitor/figures/...).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/monitor/figures/ DESTINATION ${quad_doc}/monitor/figures
        FILES_MATCHING PATTERN "*.png")
# Debian's copyright file (DEP-5) in the package's doc folder.
install(FILES ${PROJECT_SOURCE_DIR}/deploy/debian/copyright DESTINATION ${quad_doc})

# The Debian package. Its Depends: the shared libraries' packages as dpkg-shlibdeps finds them
# (Fast DDS, Fast CDR, spdlog, yaml-cpp, cpp-httplib, zstd, lz4, zlib, ...), and what the
# programs run or read: gnuplot and python3 (quad_figures), Chart.js (the dashboard),
# fastdds-tools (a discovery server), openssh-client (quad_launch --all), openssl
# (make_security.sh), procps.
set(CPACK_PACKAGE_NAME quad-dds)
set(CPACK_PACKAGE_VENDOR "quad-dds")
set(CPACK_PACKAGE_CONTACT "quad-dds maintainers <quad-dds@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Distributed multi-vehicle quadrotor simulation over Fast DDS")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Plant, observer, position and attitude controllers of each quadrotor as separate Fast DDS
 processes, a launcher, a recorder with a live dashboard, fault injection and figures.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "gnuplot-nox | gnuplot, python3, libjs-chart.js, fastdds-tools, openssh-client, openssl, procps")
set(CPACK_GENERATOR DEB)
include(CPack)
