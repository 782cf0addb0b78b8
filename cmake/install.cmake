# cmake --install: the tools in bin/, the layer libraries in lib/, their headers under
# include/vtolsim/, the data in share/vtolsim/, and a CMake package, so that another project
# can find_package(vtolsim) and link vtolsim::core alone (examples/ does, in CI).
include(CMakePackageConfigHelpers)

set(VTOL_LIBRARIES vtolsim_base vtolsim_core vtolsim_io vtolsim_analysis vtolsim_plot vtolsim_study vtolsim_report)
install(TARGETS ${VTOL_LIBRARIES} EXPORT vtolsimTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
# The headers of each layer's folders, as they are included: "sim/model.h".
foreach(folder IN ITEMS base tables aero fcs guidance plant sim io analysis plot study report)
  install(DIRECTORY "${CMAKE_SOURCE_DIR}/src/${folder}"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtolsim" FILES_MATCHING PATTERN "*.h")
endforeach()
foreach(folder IN LISTS VTOL_DATA_FOLDERS)
  install(DIRECTORY "${CMAKE_SOURCE_DIR}/${folder}" DESTINATION "${CMAKE_INSTALL_DATADIR}/vtolsim")
endforeach()
install(FILES "${CMAKE_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(DIRECTORY "${CMAKE_SOURCE_DIR}/docs/" DESTINATION "${CMAKE_INSTALL_DOCDIR}")

set(VTOL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/vtolsim")
install(EXPORT vtolsimTargets NAMESPACE vtolsim:: DESTINATION "${VTOL_CMAKE_DIR}")
configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/vtolsimConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/vtolsimConfig.cmake" INSTALL_DESTINATION "${VTOL_CMAKE_DIR}"
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/vtolsimConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/vtolsimConfig.cmake"
              "${CMAKE_BINARY_DIR}/vtolsimConfigVersion.cmake"
        DESTINATION "${VTOL_CMAKE_DIR}")
