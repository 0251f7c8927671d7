# Imp::joint_io — encoder sampling and torque output (Table 1), its safety monitor, its
# configuration and (with DDS) its device for the simulated plant; imp_joint_io.
add_library(imp_joint_io_lib STATIC joint_io.cc joint_io_cycle.cc answer_book.cc joint_io_messages.cc process_config.cc
                                    safety_monitor.cc)
add_library(Imp::joint_io ALIAS imp_joint_io_lib)
target_include_directories(imp_joint_io_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_joint_io_lib PUBLIC Imp::core Imp::wire PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  target_sources(imp_joint_io_lib PRIVATE plant_device.cc)
  target_link_libraries(imp_joint_io_lib PUBLIC Imp::runtime)
  add_executable(imp_joint_io main.cc)
  target_link_libraries(imp_joint_io PRIVATE Imp::joint_io Imp::runtime Imp::warnings)
endif()
