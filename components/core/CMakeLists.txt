# The control mathematics of the paper: model, environment, force filter, trajectory, laws,
# inverse dynamics, design check, metrics, configuration. No DDS.
add_library(imp_core
  src/arm_config.cc
  src/arm_model.cc
  src/config_node.cc
  src/config_range.cc
  src/contact.cc
  src/design_check.cc
  src/force_filter.cc
  src/impedance_law.cc
  src/inverse_dynamics.cc
  src/metrics.cc
  src/regular_file.cc
  src/potential.cc
  src/potential_registry.cc
  src/potentials/axis_blend.cc
  src/potentials/axis_shapes.cc
  src/potentials/ln_cosh.cc
  src/potentials/pseudo_huber.cc
  src/potentials/quadratic.cc
  src/potentials/saturated.cc
  src/safe_hold.cc
  src/sampled_loop.cc
  src/system_file.cc
  src/trajectory.cc
)
add_library(Imp::core ALIAS imp_core)
set_target_properties(imp_core PROPERTIES EXPORT_NAME core)  # Imp::core once installed
target_include_directories(imp_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(imp_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE $<BUILD_INTERFACE:Imp::warnings>)
