# libFuzzer harnesses (IMP_BUILD_FUZZERS, clang): the configuration loaders, the checks on
# every incoming message type, the MCAP reader and recovery, imp_live's client messages and the UDP process image frames. tools/run_fuzzers.sh runs each
# on its seed corpus in corpus/<name> for a fixed budget; docs/safety.md (Fuzzing) says how to
# run them locally.
# Tests read the source tree's configuration directly (the binaries find theirs beside them).
add_compile_definitions(IMP_DEFAULT_CONFIG="${IMP_DEFAULT_CONFIG_FILE}")
set(IMP_FUZZERS
  fuzz_system_config
  fuzz_qos_config
  fuzz_plant_profile
  fuzz_joint_command
  fuzz_controller_inputs
  fuzz_plant_io
  fuzz_mode_diagnostics
  fuzz_rdt_record
)
foreach(name ${IMP_FUZZERS})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE Imp::sim Imp::wire Imp::runtime Imp::warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The UDP process image's frame parsers (joint_io's udp_image driver and the emulated box).
add_executable(fuzz_process_image fuzz_process_image.cc)
target_link_libraries(fuzz_process_image PRIVATE imp_image_box_lib Imp::warnings)
target_link_options(fuzz_process_image PRIVATE -fsanitize=fuzzer)
# The MCAP reader and recovery (tools/mcap) on arbitrary bytes.
foreach(name fuzz_mcap_reader fuzz_mcap_recover)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE Imp::mcap Imp::warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# imp_live's client-message parser (tools/live): HTTP upgrade, WebSocket frames, Foxglove ops.
add_executable(fuzz_live_protocol fuzz_live_protocol.cc)
target_link_libraries(fuzz_live_protocol PRIVATE imp_live_protocol Imp::warnings)
target_link_options(fuzz_live_protocol PRIVATE -fsanitize=fuzzer)
