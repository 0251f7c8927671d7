# Libraries first: the control core and one step library per process. Each process's main
# (added with the DDS layer) is a thin shell over its step library.
add_subdirectory(core)

add_library(imp_steps
  force_sensor/force_sensor.cc
  impedance_controller/impedance_controller.cc
  joint_io/joint_io.cc
  trajectory_generator/trajectory_generator.cc
)
add_library(Imp::steps ALIAS imp_steps)
target_include_directories(imp_steps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imp_steps PUBLIC Imp::core PRIVATE Imp::warnings)

if(IMP_BUILD_DDS)
  add_subdirectory(transport)
endif()
