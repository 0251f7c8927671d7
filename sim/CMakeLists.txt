# The simulated plant (nonlinear arm, wall, sensor models), its disturbance profiles, and the
# in-process reproduction of the paper's experiment.
add_library(imp_sim
  experiment/experiment.cc
  experiment/run_report.cc
  experiment/system_config.cc
  plant/plant.cc
  plant/profile.cc
)
add_library(Imp::sim ALIAS imp_sim)
target_include_directories(imp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imp_sim PUBLIC Imp::force_sensor Imp::joint_io Imp::trajectory_generator
                      Imp::impedance_controller Imp::json Imp::cli PRIVATE Imp::warnings)

add_executable(imp_reproduce reproduce/reproduce_main.cc)
target_link_libraries(imp_reproduce PRIVATE Imp::sim Imp::cli Imp::warnings)

if(IMP_BUILD_DDS)
  add_executable(imp_plant plant_main.cc)
  target_link_libraries(imp_plant PRIVATE Imp::runtime Imp::sim Imp::warnings)
endif()
