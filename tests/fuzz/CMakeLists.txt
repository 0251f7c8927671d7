# libFuzzer harnesses (IMP_BUILD_FUZZERS, clang): the configuration loaders and the checks on
# every incoming message type. tools/run_fuzzers.sh runs each on its seed corpus in corpus/<name>
# for a fixed budget; docs/safety.md (Fuzzing) says how to run them locally.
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
