# vtolsim::base: what every layer shares, the simulation and the renderer alike: the input
# error, units, how every output is written and replaced, the version, where the data is.
# It links nothing but the standard library.
add_library(vtolsim_base STATIC
  checked_file.cpp
  column_table.cpp
  csv.cpp
  data_dir.cpp
  excerpt.cpp
  executables.cpp
  input_file.cpp
  line_reader.cpp
  log_reader.cpp
  manifest.cpp
  output_set.cpp
  philox.cpp
  protected_paths.cpp
  temporaries.cpp
  version.cpp
)
add_library(vtolsim::base ALIAS vtolsim_base)
# Headers are included as "base/x.h", "sim/x.h": from src/ here, from include/vtolsim once
# installed (include/ too, so that <vtolsim/sim/x.h> is the spelling for other projects).
target_include_directories(vtolsim_base PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vtolsim>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(vtolsim_base PUBLIC Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(vtolsim_base PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtolsim_base PRIVATE VTOL_VERSION="${PROJECT_VERSION}")
set_target_properties(vtolsim_base PROPERTIES EXPORT_NAME base POSITION_INDEPENDENT_CODE ON)

# The git commit, refreshed at every build (cmake/git_commit.cmake).
set(VTOL_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
add_custom_target(vtol_git_commit
  COMMAND "${CMAKE_COMMAND}" -DSRC="${CMAKE_SOURCE_DIR}" -DOUT="${VTOL_GENERATED_DIR}/git_commit.inc"
          -P "${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake"
  BYPRODUCTS "${VTOL_GENERATED_DIR}/git_commit.inc"
  COMMENT "Reading the git commit")
add_dependencies(vtolsim_base vtol_git_commit)
target_include_directories(vtolsim_base PRIVATE "$<BUILD_INTERFACE:${VTOL_GENERATED_DIR}>")
