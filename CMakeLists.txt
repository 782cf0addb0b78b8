cmake_minimum_required(VERSION 3.20)
project(vtolsim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Our code builds warning-free with these; third-party headers are included as SYSTEM.
set(VTOL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# The sanitizer build (scripts/test.sh runs it under CI=true; docs/HARDENING.md):
# clang's address, undefined-behaviour and float-to-int sanitizers over everything, every
# report fatal. VTOL_FUZZ adds libFuzzer's coverage and the fuzz targets (tests/fuzz).
option(VTOL_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow (clang)" OFF)
option(VTOL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with VTOL_SANITIZE)" OFF)
if(VTOL_SANITIZE OR VTOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VTOL_SANITIZE and VTOL_FUZZ need clang: CXX=clang++ cmake ...")
  endif()
  set(VTOL_SANITIZERS -fsanitize=address,undefined,float-cast-overflow)
  # Line tables for the reports' stacks, with the source root mapped away from them and from
  # __FILE__ (the sanitizers' own metadata still names each source file:
  # InstalledPackageBuildsTheExample tells those names from data paths).
  add_compile_options(${VTOL_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -gline-tables-only "-ffile-prefix-map=${CMAKE_SOURCE_DIR}/=")
  add_link_options(${VTOL_SANITIZERS})
  if(VTOL_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
# What the fuzzers learn from is the coverage of the libraries they link; the programs that
# are not fuzz targets leave it out (up to a sixth of their sanitizer build's time).
if(VTOL_FUZZ)
  set(VTOL_NO_FUZZ_COVERAGE -fno-sanitize=fuzzer-no-link)
endif()
# The test programs' own sources (checks and fixtures) build unoptimised: what they test is
# built with the build's flags in the libraries and programs they link and run, and -O0
# takes 40-55 % off their compile time (docs/HARDENING.md, "What CI spends").
set(VTOL_TEST_PROGRAM_OPTIONS -O0 ${VTOL_NO_FUZZ_COVERAGE})

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

include(GNUInstallDirs)
# Every program of the build goes to build/bin, beside build/share (below).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# The shipped data: vehicles/, tables/, scenes/, assets/. The programs find it at
# ../share/vtolsim from their bin/ (base/data_dir.h). The build tree is laid out the same way:
# its share/vtolsim links to the source root, which holds those four folders; nothing about where the sources
# are is compiled in.
set(VTOL_DATA_FOLDERS vehicles tables scenes assets)
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share")
if(NOT EXISTS "${CMAKE_BINARY_DIR}/share/vtolsim")
  file(CREATE_LINK "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/share/vtolsim" SYMBOLIC)
endif()

add_subdirectory(src)
option(VTOL_BUILD_RENDER "Build the OSMesa renderer (render/) and vtolsim render" ON)
if(VTOL_BUILD_RENDER AND EXISTS "${CMAKE_SOURCE_DIR}/render/CMakeLists.txt")
  add_subdirectory(render)
endif()
add_subdirectory(src/cli)
option(VTOL_BUILD_PYTHON "Build the Python package (pybind11; build/python/vtolsim)" ON)
if(VTOL_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()
include(cmake/install.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
