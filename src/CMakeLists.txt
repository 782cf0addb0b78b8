# The layers below the command line, one static library each (docs/ARCHITECTURE.md, "Layers").
# Each links only what it needs, and the exported package (cmake/vtolsimConfig.cmake.in)
# offers them under the same vtolsim:: names.
add_subdirectory(base)

# The sources of the folders that make up one layer.
function(vtol_layer_sources out)
  set(sources)
  foreach(folder IN LISTS ARGN)
    file(GLOB folder_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
    list(APPEND sources ${folder_sources})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

# vtolsim::core, the flight core: tables, aerodynamics, FCS, guidance, plant, simulation.
# It links ODE and the base only (fmt is compiled in, header-only).
vtol_layer_sources(CORE_SOURCES tables aero fcs guidance plant sim)
add_library(vtolsim_core STATIC ${CORE_SOURCES})
add_library(vtolsim::core ALIAS vtolsim_core)
target_link_libraries(vtolsim_core
  PUBLIC vtolsim_base
  PRIVATE PkgConfig::ODE fmt::fmt-header-only)

# vtolsim::io: scene files, run outputs and their provenance.
vtol_layer_sources(IO_SOURCES io)
add_library(vtolsim_io STATIC ${IO_SOURCES})
add_library(vtolsim::io ALIAS vtolsim_io)
target_link_libraries(vtolsim_io
  PUBLIC vtolsim_core nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt OpenSSL::Crypto)

# vtolsim::analysis: the linearization of the flight core's step (Eigen for the matrices).
vtol_layer_sources(ANALYSIS_SOURCES analysis)
add_library(vtolsim_analysis STATIC ${ANALYSIS_SOURCES})
add_library(vtolsim::analysis ALIAS vtolsim_analysis)
target_link_libraries(vtolsim_analysis
  PUBLIC vtolsim_core Eigen3::Eigen nlohmann_json::nlohmann_json)

# vtolsim::plot: the figures, written by gnuplot.
vtol_layer_sources(PLOT_SOURCES plot)
add_library(vtolsim_plot STATIC ${PLOT_SOURCES})
add_library(vtolsim::plot ALIAS vtolsim_plot)
target_link_libraries(vtolsim_plot
  PUBLIC vtolsim_io vtolsim_analysis
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus)

# vtolsim::study: sweeps and Monte Carlo dispersions (its counter-based random numbers).
vtol_layer_sources(STUDY_SOURCES study)
add_library(vtolsim_study STATIC ${STUDY_SOURCES})
add_library(vtolsim::study ALIAS vtolsim_study)
target_link_libraries(vtolsim_study PUBLIC vtolsim_io PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)

# vtolsim::report: a run's or a study's directory as one self-contained HTML page
# (docs/REPORT.md). It reads the directory's files alone, so it links only the base.
vtol_layer_sources(REPORT_SOURCES report)
add_library(vtolsim_report STATIC ${REPORT_SOURCES})
add_library(vtolsim::report ALIAS vtolsim_report)
target_link_libraries(vtolsim_report
  PUBLIC vtolsim_base nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

foreach(layer IN ITEMS core io analysis plot study report)
  target_compile_options(vtolsim_${layer} PRIVATE ${VTOL_WARNINGS})
  set_target_properties(vtolsim_${layer} PROPERTIES EXPORT_NAME ${layer} POSITION_INDEPENDENT_CODE ON)
endforeach()
