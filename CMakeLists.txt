cmake_minimum_required(VERSION 3.22)
# The default build keeps line tables only (-g1): backtraces and sanitizer reports still name
# file:line, and a fresh build takes about a third less time than with full -g (docs/install.md).
# Set before project() so that a cache value given on the command line still wins.
foreach(lang C CXX)
  if(NOT DEFINED CACHE{CMAKE_${lang}_FLAGS_RELWITHDEBINFO})
    set(CMAKE_${lang}_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING
        "Flags of the RelWithDebInfo build (line tables only)")
  endif()
endforeach()
project(impedance_dds VERSION 0.1.0 LANGUAGES C CXX)

# Impedance control of a 2-DOF direct-drive arm (Mendoza et al., Kybernetika 2012) as a set of
# DDS processes. The control mathematics lives in components/core and knows nothing of DDS.

option(IMP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(IMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(IMP_BUILD_DDS "Build the DDS transport, IDL and the distributed processes" ON)
option(IMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IMP_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (clang only; see docs/safety.md)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)  # processes find each other here
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(Threads REQUIRED)

# The system configuration the tests read from the sources (the binaries find theirs beside them).
set(IMP_DEFAULT_CONFIG_FILE ${PROJECT_SOURCE_DIR}/deploy/config/paper_experiment.yaml)

# Warnings as errors for our own targets only (generated DDS code is compiled without them).
add_library(imp_warnings INTERFACE)
target_compile_options(imp_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
add_library(Imp::warnings ALIAS imp_warnings)

if(IMP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IMP_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # Every library is instrumented for coverage and sanitizers; only the harnesses link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(IMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(IMP_BUILD_TESTS)
  enable_testing()
endif()

# The programs: every executable target defined outside a tests folder, found among the build's
# targets so that a new program is installed and checked (tests/programs_cli) without a list.
function(imp_collect_programs dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  set(found ${${out}})
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    get_target_property(source_dir ${target} SOURCE_DIR)
    file(RELATIVE_PATH where ${PROJECT_SOURCE_DIR} ${source_dir})
    if(type STREQUAL "EXECUTABLE" AND NOT where MATCHES "(^|/)tests(/|$)")
      list(APPEND found ${target})
    endif()
  endforeach()
  foreach(subdir ${subdirs})
    imp_collect_programs(${subdir} found)
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

if(IMP_BUILD_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(tools)
if(IMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(IMP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(tools/package)  # last: it installs the targets of every folder above
