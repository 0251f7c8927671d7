# A project outside this repository that uses the installed package (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.22)
project(impedance_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ImpedanceDds 0.1 REQUIRED)
add_executable(one_cycle one_cycle.cc)
target_link_libraries(one_cycle PRIVATE Imp::core Imp::contract)
