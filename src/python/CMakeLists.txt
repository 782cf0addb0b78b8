# vtolsim's Python package: the extension _vtolsim (pybind11, over the flight core, io and
# study layers) and the pure-Python package around it (python/vtolsim/), laid out together in
# build/python/vtolsim so that PYTHONPATH=build/python imports it (docs/PYTHON.md).
set(PYBIND11_FINDPYTHON ON)
# Debian's interpreter, which python3-numpy, python3-pytest and the notebook's packages are
# installed for, unless told otherwise (another python3 may come first on PATH).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  # CI must not pass by leaving the package (and its tests) out.
  if("$ENV{CI}" STREQUAL "true")
    set(level FATAL_ERROR)
  else()
    set(level WARNING)
  endif()
  message(${level} "vtolsim: no pybind11 or Python 3 headers (Debian: pybind11-dev python3-dev): "
                   "the Python package is not built (-DVTOL_BUILD_PYTHON=OFF says so on purpose)")
  return()
endif()

# The interpreter the tests run the package with (tests/CMakeLists.txt).
set(VTOL_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "")
set(VTOL_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/python/vtolsim")
pybind11_add_module(vtolsim_python MODULE NO_EXTRAS
  module.cpp convert.cpp run_binding.cpp scene_binding.cpp simulation_binding.cpp
  study_binding.cpp tools_binding.cpp)
target_link_libraries(vtolsim_python PRIVATE vtolsim::study vtolsim::io)
target_compile_options(vtolsim_python PRIVATE ${VTOL_WARNINGS})
set_target_properties(vtolsim_python PROPERTIES
  OUTPUT_NAME _vtolsim LIBRARY_OUTPUT_DIRECTORY "${VTOL_PYTHON_PACKAGE_DIR}")

# The package's Python files beside the extension (copied again whenever one changes).
file(GLOB VTOL_PYTHON_FILES CONFIGURE_DEPENDS
  "${CMAKE_SOURCE_DIR}/python/vtolsim/*.py" "${CMAKE_SOURCE_DIR}/python/vtolsim/*.pyi"
  "${CMAKE_SOURCE_DIR}/python/vtolsim/py.typed")
foreach(file IN LISTS VTOL_PYTHON_FILES)
  get_filename_component(name "${file}" NAME)
  configure_file("${file}" "${VTOL_PYTHON_PACKAGE_DIR}/${name}" COPYONLY)
endforeach()

# Installed into the prefix's site-packages (a virtual environment's, by default: Debian's
# system Python takes packages from pip or apt only).
set(VTOL_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "Where cmake --install puts the vtolsim Python package, relative to the prefix")
install(TARGETS vtolsim_python LIBRARY DESTINATION "${VTOL_PYTHON_INSTALL_DIR}/vtolsim")
install(FILES ${VTOL_PYTHON_FILES} DESTINATION "${VTOL_PYTHON_INSTALL_DIR}/vtolsim")
