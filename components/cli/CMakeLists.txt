# Imp::cli — the command line of every binary (CLI11, --version, usage errors, exit statuses).
find_package(CLI11 REQUIRED)

set(IMP_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc)
# Re-run on every build so that the commit is current; the file only changes with the commit.
add_custom_target(imp_version_cc
  BYPRODUCTS ${IMP_VERSION_CC}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/src/version.cc.in -DOUTPUT=${IMP_VERSION_CC}
          -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  COMMENT "" VERBATIM)

add_library(imp_cli STATIC src/app.cc src/data_dir.cc ${IMP_VERSION_CC})
add_dependencies(imp_cli imp_version_cc)
add_library(Imp::cli ALIAS imp_cli)
target_include_directories(imp_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imp_cli PUBLIC CLI11::CLI11 PRIVATE Imp::warnings)
