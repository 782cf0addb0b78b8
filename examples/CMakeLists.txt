# A program of another project's: it finds the installed vtolsim package and links the flight
# core and the io layer, for the vehicle file (no plots, no renderer). CI builds it against a temporary
# install (tests/scripts/check_installed_package.sh):
#   cmake --install build --prefix /tmp/vtolsim
#   cmake -S examples -B /tmp/example -DCMAKE_PREFIX_PATH=/tmp/vtolsim && cmake --build /tmp/example
cmake_minimum_required(VERSION 3.20)
project(vtolsim_example LANGUAGES CXX)

find_package(vtolsim 0.1 REQUIRED)

add_executable(fly_high_start fly_high_start.cpp)
target_compile_features(fly_high_start PRIVATE cxx_std_20)
target_link_libraries(fly_high_start PRIVATE vtolsim::io)
target_compile_definitions(fly_high_start PRIVATE VTOLSIM_DATA_DIR="${vtolsim_DATA_DIR}")
