# One target per folder (docs/architecture.md, "Layers"): core and cli, the transport (DDS),
# wire and runtime, then one library per process with its thin main.cc.
add_subdirectory(core)
add_subdirectory(cli)
if(IMP_BUILD_DDS)
  add_subdirectory(transport)
endif()
add_subdirectory(wire)
add_subdirectory(runtime)
add_subdirectory(force_sensor)
add_subdirectory(joint_io)
add_subdirectory(trajectory_generator)
add_subdirectory(impedance_controller)
