# Imp::trajectory_generator — eq. (26) through (27–28), its configuration;
# imp_trajectory_generator.
add_library(imp_trajectory_generator_lib STATIC process_config.cc trajectory_generator.cc)
add_library(Imp::trajectory_generator ALIAS imp_trajectory_generator_lib)
target_include_directories(imp_trajectory_generator_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_trajectory_generator_lib PUBLIC Imp::core PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  add_executable(imp_trajectory_generator main.cc)
  target_link_libraries(imp_trajectory_generator PRIVATE Imp::trajectory_generator Imp::runtime
                        Imp::warnings)
endif()
