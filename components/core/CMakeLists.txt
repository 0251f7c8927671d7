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
  src/safe_hold.cc
  src/system_file.cc
  src/trajectory.cc
)
add_library(Imp::core ALIAS imp_core)
set_target_properties(imp_core PROPERTIES EXPORT_NAME core)  # Imp::core once installed
target_include_directories(imp_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
target_link_libraries(imp_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE $<BUILD_INTERFACE:Imp::warnings>)
