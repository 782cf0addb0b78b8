add_library(vtol STATIC
  placeholder.cpp
)
target_include_directories(vtol PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtol PUBLIC Eigen3::Eigen PRIVATE PkgConfig::ODE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(vtol PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtol PUBLIC VTOL_DEFAULT_DATA_DIR="${VTOL_DATA_DIR}")
