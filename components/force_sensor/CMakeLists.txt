# Imp::force_sensor — bias removal and range check (Table 2), its configuration, its F/T devices:
# the ATI Net F/T driver (RDT over UDP, no DDS) and (with DDS) the simulated plant's sensor;
# imp_force_sensor.
add_library(imp_force_sensor_lib STATIC force_sensor.cc ft_freshness.cc netft_device.cc
                                        process_config.cc rdt.cc rdt_stream.cc)
add_library(Imp::force_sensor ALIAS imp_force_sensor_lib)
target_include_directories(imp_force_sensor_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
find_package(Threads REQUIRED)
target_link_libraries(imp_force_sensor_lib PUBLIC Imp::core Threads::Threads PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  add_executable(imp_force_sensor main.cc plant_ft_device.cc)
  target_link_libraries(imp_force_sensor PRIVATE Imp::force_sensor Imp::runtime Imp::cli
                        Imp::warnings)
endif()
