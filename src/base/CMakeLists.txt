# vtol_base: what every layer shares, the simulation and the renderer alike. For now the one
# way outputs are written (output_set.h); it links nothing but the standard library.
add_library(vtol_base STATIC
  checked_file.cpp
  manifest.cpp
  output_set.cpp
  protected_paths.cpp
  temporaries.cpp
)
target_include_directories(vtol_base PUBLIC "${CMAKE_SOURCE_DIR}/src")
target_link_libraries(vtol_base PUBLIC Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(vtol_base PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtol_base PRIVATE VTOL_VERSION="${PROJECT_VERSION}")
