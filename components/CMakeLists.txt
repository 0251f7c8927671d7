# Libraries first: the control core and one step library per process. Each process's main
# (added with the DDS layer) is a thin shell over its step library.
add_subdirectory(core)
add_subdirectory(cli)

add_library(imp_steps
  force_sensor/force_sensor.cc
  force_sensor/process_config.cc
  impedance_controller/controller_cycle.cc
  impedance_controller/impedance_controller.cc
  impedance_controller/input_guard.cc
  impedance_controller/process_config.cc
  joint_io/joint_io.cc
  joint_io/joint_io_cycle.cc
  joint_io/process_config.cc
  joint_io/safety_monitor.cc
  trajectory_generator/process_config.cc
  trajectory_generator/trajectory_generator.cc
)
add_library(Imp::steps ALIAS imp_steps)
target_include_directories(imp_steps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imp_steps PUBLIC Imp::core PRIVATE Imp::warnings)

# The DDS-free half of the process shell and the wire: the QoS file, command-line values, the
# conversions between step types and message values (plain structs of messages.h) and the
# checks on incoming messages. Built without DDS too, for the fuzzers (tests/fuzz).
add_library(imp_wire
  runtime/cli.cc
  runtime/qos_profile.cc
  wire/convert.cc
  wire/inbound.cc
)
add_library(Imp::wire ALIAS imp_wire)
target_include_directories(imp_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                           ${CMAKE_CURRENT_SOURCE_DIR}/transport/include)
target_link_libraries(imp_wire PUBLIC Imp::steps Imp::cli PRIVATE Imp::warnings)

if(IMP_BUILD_DDS)
  add_subdirectory(transport)
  find_package(spdlog REQUIRED)

  # The process shell (options, signals, clocks, readiness, diagnostics) over the transport.
  # Vendor-neutral: only Imp::transport.
  add_library(imp_runtime
    runtime/component.cc
    runtime/cpu_idle_poll.cc
    runtime/cpus.cc
    runtime/stall_probe.cc
    runtime/latency_stats.cc
    runtime/log.cc
    runtime/periodic_clock.cc
    runtime/process.cc
    runtime/stop_signal.cc
    wire/topic_table.cc
    joint_io/plant_device.cc
  )
  add_library(Imp::runtime ALIAS imp_runtime)
  target_include_directories(imp_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_runtime PUBLIC Imp::wire Imp::cli Imp::transport Threads::Threads
                        PRIVATE spdlog::spdlog Imp::warnings)
  target_compile_definitions(imp_runtime PUBLIC IMP_DEFAULT_CONFIG="${IMP_DEFAULT_CONFIG_FILE}")

  foreach(process force_sensor joint_io trajectory_generator impedance_controller)
    add_executable(imp_${process} ${process}/main.cc)
    target_link_libraries(imp_${process} PRIVATE Imp::runtime Imp::warnings)
  endforeach()
endif()
