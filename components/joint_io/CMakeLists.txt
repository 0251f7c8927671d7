# Imp::joint_io — encoder sampling and torque output (Table 1), its safety monitor, its
# configuration, the joint device boundary (a C ABI, joint_device_abi.h, and its plug-in loader)
# and (with DDS) the simulated plant's device through it; imp_joint_io.
add_library(imp_joint_io_lib STATIC answer_book.cc device_plugin.cc joint_device.cc joint_io.cc
                                    joint_io_cycle.cc joint_io_messages.cc process_config.cc
                                    safety_monitor.cc)
add_library(Imp::joint_io ALIAS imp_joint_io_lib)
target_include_directories(imp_joint_io_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_joint_io_lib PUBLIC Imp::core Imp::wire ${CMAKE_DL_LIBS}
                      PRIVATE Imp::warnings)
add_subdirectory(udp_image)  # the example driver's plug-in, built with joint_io
if(IMP_BUILD_DDS)
  target_sources(imp_joint_io_lib PRIVATE plant_device.cc)
  target_link_libraries(imp_joint_io_lib PUBLIC Imp::runtime)
  add_executable(imp_joint_io main.cc)
  target_link_libraries(imp_joint_io PRIVATE Imp::joint_io Imp::runtime Imp::warnings)
  add_dependencies(imp_joint_io imp_joint_device_udp_image)
endif()
