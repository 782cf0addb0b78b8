# vtol_base: what every layer shares, the simulation and the renderer alike. For now the one
# way outputs are written (output_set.h); it links nothing but the standard library.
add_library(vtol_base STATIC
  checked_file.cpp
  csv.cpp
  executables.cpp
  manifest.cpp
  output_set.cpp
  protected_paths.cpp
  temporaries.cpp
  version.cpp
)
target_include_directories(vtol_base PUBLIC "${CMAKE_SOURCE_DIR}/src")
target_link_libraries(vtol_base PUBLIC Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(vtol_base PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtol_base PRIVATE VTOL_VERSION="${PROJECT_VERSION}")

# The git commit, refreshed at every build (cmake/git_commit.cmake).
set(VTOL_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
add_custom_target(vtol_git_commit
  COMMAND "${CMAKE_COMMAND}" -DSRC="${CMAKE_SOURCE_DIR}" -DOUT="${VTOL_GENERATED_DIR}/git_commit.inc"
          -P "${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake"
  BYPRODUCTS "${VTOL_GENERATED_DIR}/git_commit.inc"
  COMMENT "Reading the git commit")
add_dependencies(vtol_base vtol_git_commit)
target_include_directories(vtol_base PRIVATE "${VTOL_GENERATED_DIR}")
