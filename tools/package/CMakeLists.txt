# Installing and packaging (docs/install.md): `cmake --install BUILD --prefix P` puts the programs
# in P/bin, the data in P/share/impedance_dds, and Imp::core + Imp::contract (the control
# mathematics and the message types) with their headers and a package config for
# find_package(ImpedanceDds); `cpack -G DEB` makes a Debian package of the same tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The data every program looks up beside itself (imp/cli/data_dir.h), mirrored from the sources.
# The build tree gets symbolic links, so a binary in build/bin reads the sources' files.
set(IMP_DATA_DIR_NAME impedance_dds)
set(IMP_DATA_FOLDERS deploy/config deploy/deployments sim/profiles idl tools/live/web)
set(IMP_BUILD_DATA_DIR ${CMAKE_BINARY_DIR}/share/${IMP_DATA_DIR_NAME})
foreach(folder ${IMP_DATA_FOLDERS} tools/report tools/design)
  get_filename_component(parent ${IMP_BUILD_DATA_DIR}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${IMP_BUILD_DATA_DIR}/${folder} SYMBOLIC)
endforeach()

set(IMP_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/${IMP_DATA_DIR_NAME})
foreach(folder ${IMP_DATA_FOLDERS})
  get_filename_component(parent ${folder} DIRECTORY)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder} DESTINATION ${IMP_INSTALL_DATA_DIR}/${parent}
          PATTERN __pycache__ EXCLUDE PATTERN "*.py" EXCLUDE)
endforeach()
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/report/plot_report.py
        DESTINATION ${IMP_INSTALL_DATA_DIR}/tools/report)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/design/plot_pareto.py
        DESTINATION ${IMP_INSTALL_DATA_DIR}/tools/design)

# imp_deploy (Python) with its modules; bin/imp_deploy is a link to it.
file(GLOB IMP_DEPLOY_MODULES ${PROJECT_SOURCE_DIR}/deploy/*.py)
install(FILES ${IMP_DEPLOY_MODULES} DESTINATION ${IMP_INSTALL_DATA_DIR}/deploy)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/imp_deploy ${PROJECT_SOURCE_DIR}/deploy/hosts.sh
        DESTINATION ${IMP_INSTALL_DATA_DIR}/deploy)
install(CODE "file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  file(CREATE_LINK ../${IMP_INSTALL_DATA_DIR}/deploy/imp_deploy
       \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/imp_deploy\" SYMBOLIC)")

# Every program (imp_collect_programs in the top-level CMakeLists.txt: no list to keep).
set(IMP_PROGRAMS "")
imp_collect_programs(${PROJECT_SOURCE_DIR} IMP_PROGRAMS)
install(TARGETS ${IMP_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# joint_io's example plug-in, beside imp_joint_io where a plug-in NAME is looked for.
install(TARGETS imp_joint_device_udp_image LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR})

# The libraries a downstream project builds against, as Imp::core and Imp::contract.
set(IMP_EXPORTED imp_core)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/components/core/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET imp_contract)
  list(APPEND IMP_EXPORTED imp_contract)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/components/contract/include/
                    ${CMAKE_BINARY_DIR}/components/contract/generated/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(TARGETS ${IMP_EXPORTED} EXPORT ImpedanceDdsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(IMP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ImpedanceDds)
install(EXPORT ImpedanceDdsTargets NAMESPACE Imp:: DESTINATION ${IMP_CMAKE_DIR})
configure_package_config_file(ImpedanceDdsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ImpedanceDdsConfig.cmake INSTALL_DESTINATION ${IMP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ImpedanceDdsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ImpedanceDdsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ImpedanceDdsConfigVersion.cmake
        DESTINATION ${IMP_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Debian package: Debian's own packages as dependencies (dpkg-shlibdeps finds the libraries'
# packages; the scripts' needs are listed).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME impedance-dds)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Distributed impedance control of robot manipulators over DDS")
set(CPACK_PACKAGE_CONTACT "impedance-dds developers <impedance-dds@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-yaml, python3-matplotlib, iproute2")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, libeigen3-dev, libyaml-cpp-dev, fastdds-tools")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
include(CPack)
