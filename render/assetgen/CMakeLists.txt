# make_assets: writes the helicopter and airfield (with its windsock) models (binary glTF)
# that the renderer loads with assimp. Run it after editing the generator and commit its output:
#   build/bin/make_assets assets/
add_executable(make_assets
  main.cpp
  mesh_builder.cpp
  glb_writer.cpp
  helicopter.cpp
  airfield.cpp
  windsock.cpp
)
target_link_libraries(make_assets PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(make_assets PRIVATE ${VTOL_WARNINGS} ${VTOL_NO_FUZZ_COVERAGE})
target_include_directories(make_assets PRIVATE "${CMAKE_SOURCE_DIR}")
