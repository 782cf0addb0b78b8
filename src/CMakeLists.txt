add_library(vtol STATIC
  tables/csv.cpp
  tables/breakpoints.cpp
  tables/quantities.cpp
  tables/trim_table.cpp
  tables/vehicle.cpp
  aero/near_trim.cpp
  fcs/gains.cpp
  fcs/control_law.cpp
  guidance/schedule.cpp
  plant/rigid_body.cpp
  sim/model.cpp
  sim/simulation.cpp
  sim/run.cpp
  sim/batch.cpp
  io/scene_file.cpp
  io/run_outputs.cpp
)
target_include_directories(vtol PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtol
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::ODE tomlplusplus::tomlplusplus fmt::fmt)
target_compile_options(vtol PRIVATE ${VTOL_WARNINGS})
target_compile_definitions(vtol PRIVATE VTOL_DEFAULT_DATA_DIR="${VTOL_DATA_DIR}")
