# Imp::force_sensor — bias removal and range check (Table 2), its configuration; imp_force_sensor.
add_library(imp_force_sensor_lib STATIC force_sensor.cc process_config.cc)
add_library(Imp::force_sensor ALIAS imp_force_sensor_lib)
target_include_directories(imp_force_sensor_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_force_sensor_lib PUBLIC Imp::core PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  add_executable(imp_force_sensor main.cc)
  target_link_libraries(imp_force_sensor PRIVATE Imp::force_sensor Imp::runtime Imp::warnings)
endif()
