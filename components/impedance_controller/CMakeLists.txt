# Imp::impedance_controller — the law (14) with (23)/(24)/(25), the filter (46), its input
# guard, its configuration and its message conversions; imp_impedance_controller.
add_library(imp_impedance_controller_lib STATIC
  controller_cycle.cc
  controller_messages.cc
  impedance_controller.cc
  input_guard.cc
  process_config.cc)
add_library(Imp::impedance_controller ALIAS imp_impedance_controller_lib)
target_include_directories(imp_impedance_controller_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_impedance_controller_lib PUBLIC Imp::core Imp::wire
                      PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  add_executable(imp_impedance_controller main.cc)
  target_link_libraries(imp_impedance_controller PRIVATE Imp::impedance_controller Imp::runtime
                        Imp::warnings)
endif()
