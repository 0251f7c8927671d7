# Unit tests: one file per unit, GoogleTest, registered with ctest.
# Tests read the source tree's configuration directly (the binaries find theirs beside them).
add_compile_definitions(IMP_DEFAULT_CONFIG="${IMP_DEFAULT_CONFIG_FILE}")
find_package(GTest REQUIRED)
include(GoogleTest)

function(imp_add_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE Imp::sim Imp::wire Imp::runtime GTest::gtest
                        GTest::gtest_main Imp::warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
endfunction()

# System tests (real processes, DDS): each binary's tests through a main that gives every test
# process a fresh TempDir (support/fresh_tmpdir_main.cc). Those matching PARALLEL (a gtest
# filter) judge no wall-clock timing — lockstep runs, refusals, security handshakes — and may run
# beside each other (ctest -j); the rest judge real-time behaviour and run alone (RUN_SERIAL), so
# that no deadline is judged on a machine other tests are loading. (Not a label of their own:
# gtest_discover_tests cannot pass a list-valued property such as two labels.)
add_library(imp_test_main STATIC support/fresh_tmpdir_main.cc)
target_link_libraries(imp_test_main PUBLIC GTest::gtest Imp::warnings)
function(imp_discover_system_tests target)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT;PARALLEL" "PROPERTIES;EXTRA" ${ARGN})
  set(serial "")
  if(ARG_PARALLEL)
    gtest_discover_tests(${target} ${ARG_EXTRA} DISCOVERY_TIMEOUT 30 TEST_FILTER "${ARG_PARALLEL}"
      PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT} ${ARG_PROPERTIES})
    set(serial "-${ARG_PARALLEL}")
  endif()
  gtest_discover_tests(${target} ${ARG_EXTRA} DISCOVERY_TIMEOUT 30 TEST_FILTER "${serial}"
    PROPERTIES LABELS ${ARG_LABEL} RUN_SERIAL TRUE TIMEOUT ${ARG_TIMEOUT} ${ARG_PROPERTIES})
endfunction()

# A system test binary of SOURCES (and INCLUDES, LIBS): the system test main, where the build's programs are
# (IMP_RUN_EXE, IMP_BIN_DIR, IMP_DEFAULT_QOS) and DEFINITIONS, built after imp_run, the five
# processes and DEPENDS; DISCOVER: the arguments of imp_discover_system_tests (none: the caller
# registers the binary itself).
function(imp_add_system_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;LIBS;DEFINITIONS;DEPENDS;DISCOVER" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} imp_test_main Imp::warnings)
  target_compile_definitions(${name} PRIVATE
    IMP_RUN_EXE="$<TARGET_FILE:imp_run>" IMP_BIN_DIR="$<TARGET_FILE_DIR:imp_run>"
    IMP_DEFAULT_QOS="${PROJECT_SOURCE_DIR}/deploy/config/qos.yaml" ${ARG_DEFINITIONS})
  add_dependencies(${name} imp_run imp_plant imp_force_sensor imp_joint_io imp_trajectory_generator
                   imp_impedance_controller ${ARG_DEPENDS})
  if(ARG_DISCOVER)
    imp_discover_system_tests(${name} ${ARG_DISCOVER})
  endif()
endfunction()

imp_add_test(arm_model_test)
imp_add_test(force_filter_test)
imp_add_test(trajectory_test)
imp_add_test(impedance_law_test)
imp_add_test(inverse_dynamics_test)
imp_add_test(metrics_test)
imp_add_test(config_test)
imp_add_test(process_config_test)
imp_add_test(plant_test)
imp_add_test(steps_test)
imp_add_test(experiment_test)
imp_add_test(allocation_test)
# Its replaced global operator new/delete are malloc/free; optimised, GCC pairs an inlined new
# with the free inside the replaced delete and warns (a false positive for replaced operators).
target_compile_options(allocation_test PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-mismatched-new-delete>)
imp_add_test(safety_monitor_test)
imp_add_test(input_guard_test)
imp_add_test(controller_cycle_test)
imp_add_test(joint_io_cycle_test)
imp_add_test(answer_book_test)
imp_add_test(periodic_clock_test)
imp_add_test(miss_attribution_test)
imp_add_test(mailbox_test)
imp_add_test(torque_rate_limit_test)
imp_add_test(rdt_test)
imp_add_test(rdt_stream_test)
imp_add_test(ft_freshness_test)
# The Net F/T driver against the emulated box over real UDP on loopback (no DDS).
imp_add_test(netft_device_test)
target_link_libraries(netft_device_test PRIVATE imp_netft_box_lib)
# The joint device boundary: the plug-ins of joint_device_plugins/ (one per way one is refused).
foreach(variant good other_version no_api_symbol missing_function failing_check)
  add_library(imp_joint_device_test_${variant} MODULE joint_device_plugins/test_device.cc)
  string(TOUPPER ${variant} variant_upper)
  target_compile_definitions(imp_joint_device_test_${variant} PRIVATE
    IMP_TEST_DEVICE_VARIANT=IMP_${variant_upper})
  target_include_directories(imp_joint_device_test_${variant} PRIVATE
    ${PROJECT_SOURCE_DIR}/components)
  target_link_libraries(imp_joint_device_test_${variant} PRIVATE Imp::warnings)
  set_target_properties(imp_joint_device_test_${variant} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins PREFIX "lib"
    OUTPUT_NAME imp_joint_device_test_${variant} CXX_VISIBILITY_PRESET hidden)
  list(APPEND IMP_TEST_DEVICE_PLUGINS imp_joint_device_test_${variant})
endforeach()
if(IMP_BUILD_DDS)
  imp_add_test(joint_device_test)
  add_dependencies(joint_device_test ${IMP_TEST_DEVICE_PLUGINS})
  target_compile_definitions(joint_device_test PRIVATE
    IMP_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
endif()
# The UDP process image: codec against byte vectors, the order of frames, the emulated box.
imp_add_test(process_image_test)
target_link_libraries(process_image_test PRIVATE imp_image_box_lib)
# Potentials by name; support/quartic_potential.cc is the test tree's own (docs/design.md).
add_executable(potential_test potential_test.cc support/quartic_potential.cc)
target_link_libraries(potential_test PRIVATE Imp::sim Imp::wire Imp::runtime GTest::gtest
                      GTest::gtest_main Imp::warnings)
gtest_discover_tests(potential_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
# imp_design check over the whole system (tools/design).
add_executable(design_check_test design_check_test.cc)
target_link_libraries(design_check_test PRIVATE imp_design_lib GTest::gtest GTest::gtest_main
                      Imp::warnings)
gtest_discover_tests(design_check_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
# imp_design sweep: the study, its thread pool and its statistics (tools/design).
foreach(test study_test paired_stats_test run_files_test)
  add_executable(${test} ${test}.cc)
  target_link_libraries(${test} PRIVATE imp_design_lib GTest::gtest GTest::gtest_main
                        Imp::warnings)
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
endforeach()

# The MCAP library (no DDS).
add_executable(mcap_test mcap_test.cc)
target_link_libraries(mcap_test PRIVATE Imp::mcap GTest::gtest GTest::gtest_main Imp::warnings)
gtest_discover_tests(mcap_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
imp_add_test(inbound_test)
imp_add_test(qos_config_test)
imp_add_test(run_report_test)

# Layers that depend one way (docs/architecture.md): every #include of components/, sim/ and
# tools/ checked against the layer table, and the checker itself shown to catch a wrong one.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME layers_checker COMMAND Python3::Interpreter
         ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
set_tests_properties(layers layers_checker PROPERTIES LABELS unit)

# Every reference in README, docs/ and idl/ resolves inside the repository (docs/architecture.md).
add_test(NAME links COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME links_checker COMMAND Python3::Interpreter
         ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py --self-test)
set_tests_properties(links links_checker PROPERTIES LABELS unit)

# The reproduction command itself: exit codes and output shape.
add_test(NAME reproduce_cli COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:imp_reproduce> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reproduce_cli
  -P ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_cli_test.cmake)
set_tests_properties(reproduce_cli PROPERTIES LABELS unit)

# imp_design check as a user runs it: exit statuses, table and JSON rows.
add_test(NAME design_cli COMMAND ${CMAKE_COMMAND}
  -DEXE=$<TARGET_FILE:imp_design> -DCONFIG=${IMP_DEFAULT_CONFIG_FILE}
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/design_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/design_cli_test.cmake)
set_tests_properties(design_cli PROPERTIES LABELS unit)

if(IMP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(control_cycle_bench bench/control_cycle_bench.cc)
  target_link_libraries(control_cycle_bench PRIVATE Imp::sim benchmark::benchmark Imp::warnings)
endif()

# The distributed system, for real: processes on their own DDS domains (label "system").
if(IMP_BUILD_DDS)
  add_executable(cpu_idle_poll_test cpu_idle_poll_test.cc)
  target_link_libraries(cpu_idle_poll_test PRIVATE Imp::runtime GTest::gtest GTest::gtest_main
                        Imp::warnings)
  gtest_discover_tests(cpu_idle_poll_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

  imp_add_system_test(system_test SOURCES system_test.cc LIBS Imp::sim
    DEFINITIONS IMP_HOST_STALL_EXE="$<TARGET_FILE:imp_host_stall>"
    DEPENDS imp_rogue imp_host_stall
    DISCOVER LABEL system TIMEOUT 600
      PARALLEL "Lockstep.*:Processes.*:Faults.ASecondAnswererIsRefusedAndTheArmHeldLockstep")

  # imp_run --study: a Monte Carlo study confirmed across processes (about 30 s).
  imp_add_system_test(study_runs_system_test SOURCES study_runs_system_test.cc LIBS imp_design_lib
    DISCOVER LABEL system TIMEOUT 300 PARALLEL
      "StudyRunsSystem.ThreeDrawsAcrossProcessesAreTheInProcessStudy:StudyRunsSystem.BadInput*")

  # joint_io through the udp_image plug-in and imp_udp_image_emulator (UDP on loopback), and
  # the refused plug-ins of joint_device_plugins/.
  imp_add_system_test(joint_device_system_test SOURCES joint_device_system_test.cc LIBS Imp::sim
    DEFINITIONS IMP_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins"
    DEPENDS imp_udp_image_emulator imp_joint_device_udp_image ${IMP_TEST_DEVICE_PLUGINS}
    DISCOVER LABEL system TIMEOUT 300
      PARALLEL "UdpImage.RefusedPlugins*:UdpImage.LockstepIsRefused*")
  # The simulated rig through the Net F/T driver and imp_netft_emulator (UDP on loopback).
  imp_add_system_test(netft_system_test SOURCES netft_system_test.cc LIBS Imp::sim
    DEPENDS imp_netft_emulator
    DISCOVER LABEL system TIMEOUT 300 PARALLEL "NetFt.LockstepIsRefused*")
endif()

# imp_run's parts without DDS: its options, launch plan, fault plan, fault judge, JSON report,
# status file.
if(IMP_BUILD_DDS)
  foreach(test run_options_test fault_plan_test fault_judge_test run_json_test
               status_file_test launch_plan_test study_runs_test recording_check_test)
    add_executable(${test} ${test}.cc)
    target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${test} PRIVATE imp_run_lib GTest::gtest GTest::gtest_main
                          Imp::warnings)
    gtest_discover_tests(${test} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
  endforeach()
endif()

# imp_live's client-message parser (tools/live, no sockets or DDS): frames, upgrade, ops.
add_executable(live_protocol_test live_protocol_test.cc)
target_link_libraries(live_protocol_test PRIVATE imp_live_protocol GTest::gtest GTest::gtest_main
                      Imp::warnings)
gtest_discover_tests(live_protocol_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

# The recorder for real: imp_run --record, signals, recovery; read back by @mcap/core (Node.js,
# packages installed by tools/install_deps.sh with npm ci into tests/mcap_interop).
if(IMP_BUILD_DDS)
  add_executable(recorder_parts_test recorder_parts_test.cc)
  target_link_libraries(recorder_parts_test PRIVATE imp_record_lib GTest::gtest GTest::gtest_main
                        Imp::warnings)
  gtest_discover_tests(recorder_parts_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

  # The JSON of imp_rogue and imp_report (no DDS entity, label "unit").
  add_executable(rogue_report_test rogue_report_test.cc)
  target_link_libraries(rogue_report_test PRIVATE imp_rogue_lib GTest::gtest GTest::gtest_main
                        Imp::warnings)
  gtest_discover_tests(rogue_report_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)
  add_executable(report_writer_test report_writer_test.cc)
  target_link_libraries(report_writer_test PRIVATE imp_report_lib GTest::gtest GTest::gtest_main
                        Imp::warnings)
  gtest_discover_tests(report_writer_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

  # A recording of schema version 2 (tests/data) read through today's types.
  add_executable(schema_versions_test schema_versions_test.cc)
  target_link_libraries(schema_versions_test PRIVATE imp_report_lib GTest::gtest GTest::gtest_main
                        Imp::warnings)
  target_compile_definitions(schema_versions_test PRIVATE IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(schema_versions_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

  find_program(IMP_NODE node REQUIRED)
  imp_add_system_test(record_test
    SOURCES record_test.cc ${PROJECT_SOURCE_DIR}/tools/run/child_process.cc
    INCLUDES ${PROJECT_SOURCE_DIR}/tools LIBS Imp::mcap Imp::json
    DEFINITIONS IMP_NODE="${IMP_NODE}" IMP_INTEROP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mcap_interop"
    DEPENDS imp_record imp_mcap imp_live
    DISCOVER LABEL system TIMEOUT 120 EXTRA NO_PRETTY_VALUES
      PARALLEL "Recorder/RecordInteropTest.*")

  # imp_live with real clients during a wall-clock run: Foxglove's ws-protocol client decodes
  # every channel, headless Chromium shows the page changing (tests/live_system_test.py; npm
  # packages of tests/live_interop installed by tools/install_deps.sh).
  # Without Chromium the build still configures; the test then fails, naming what is missing.
  find_program(IMP_CHROMIUM chromium)
  if(NOT IMP_CHROMIUM)
    message(WARNING "chromium not found: test live_system will fail (tools/install_deps.sh)")
    set(IMP_CHROMIUM chromium-not-installed)
  endif()
  add_test(NAME live_system
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/live_system_test.py
                   --bin $<TARGET_FILE_DIR:imp_run> --interop ${CMAKE_CURRENT_SOURCE_DIR}/live_interop
                   --chromium ${IMP_CHROMIUM} --node ${IMP_NODE})
  set_tests_properties(live_system PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 150)
  # The same with imp_live joining the (Fast DDS) system through Cyclone DDS (--vendors live=).
  add_test(NAME live_system_cyclone
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/live_system_test.py
                   --bin $<TARGET_FILE_DIR:imp_run> --interop ${CMAKE_CURRENT_SOURCE_DIR}/live_interop
                   --chromium ${IMP_CHROMIUM} --node ${IMP_NODE} --live-vendor cyclone --domain 91)
  set_tests_properties(live_system_cyclone PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 150)

  # DDS Security on both vendors (docs/security.md): keys made by imp_deploy keys in a temporary
  # folder; plain participants written on each vendor's own API try to join a secure run.
  add_executable(plain_fastdds_probe security/plain_fastdds_probe.cc)
  target_link_libraries(plain_fastdds_probe PRIVATE imp_idl_fastdds Imp::warnings)
  add_executable(secure_ds_probe security/secure_ds_probe.cc)
  target_link_libraries(secure_ds_probe PRIVATE imp_idl_fastdds Imp::warnings)
  add_executable(plain_cyclone_probe security/plain_cyclone_probe.cc)
  target_link_libraries(plain_cyclone_probe PRIVATE imp_idl_cyclone Imp::warnings)
  # Serial: PlainProbes (its probes listen for a fixed time) and Capture (tcpdump on lo would
  # also see the other tests' plain traffic).
  imp_add_system_test(security_test
    SOURCES security/security_test.cc ${PROJECT_SOURCE_DIR}/tools/run/child_process.cc
    INCLUDES ${PROJECT_SOURCE_DIR}/tools LIBS Imp::sim
    DEFINITIONS IMP_DEPLOY="${PROJECT_SOURCE_DIR}/deploy/imp_deploy"
      IMP_PROBE_DIR="$<TARGET_FILE_DIR:plain_fastdds_probe>" IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      IMP_NODE="${IMP_NODE}" IMP_INTEROP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mcap_interop"
    DEPENDS imp_rogue plain_fastdds_probe plain_cyclone_probe secure_ds_probe imp_record
      imp_replay imp_mcap
    DISCOVER LABEL system TIMEOUT 300 EXTRA NO_PRETTY_VALUES PARALLEL
      "SecureLockstep.*:Permissions.*:BadIdentity.*:Revocation.*:SecureRecording.*:SecureDiscoveryServer.*:SecureBridge.*")

  # imp_run as a supervisor: no orphans when it is killed, usage errors before anything starts.
  imp_add_system_test(supervise_test
    SOURCES supervise_test.cc ${PROJECT_SOURCE_DIR}/tools/run/child_process.cc
    INCLUDES ${PROJECT_SOURCE_DIR}/tools LIBS Imp::core Imp::json DEPENDS imp_record
    DISCOVER LABEL system TIMEOUT 120 EXTRA NO_PRETTY_VALUES)
  if(IMP_BUILD_BENCHMARKS)  # figures for tools/benchmark.sh, not a test
    add_executable(record_bench bench/record_bench.cc ${PROJECT_SOURCE_DIR}/tools/run/child_process.cc)
    target_include_directories(record_bench PRIVATE ${PROJECT_SOURCE_DIR}/tools)
    target_link_libraries(record_bench PRIVATE Imp::mcap Imp::transport Imp::warnings)
  endif()
endif()

# --observers: a writer's readiness counts the recorder's reader beyond the system's (real
# participants of each vendor, domains 171 and 172).
if(IMP_BUILD_DDS)
  imp_add_system_test(observers_test SOURCES observers_test.cc LIBS Imp::runtime
    INCLUDES ${PROJECT_SOURCE_DIR}/components/transport/tests
    DISCOVER LABEL dds TIMEOUT 60 EXTRA NO_PRETTY_VALUES PARALLEL "*")
  imp_add_system_test(realtime_test SOURCES realtime_test.cc LIBS Imp::runtime
    INCLUDES ${PROJECT_SOURCE_DIR}/components/transport/tests
    DISCOVER LABEL dds TIMEOUT 60 EXTRA NO_PRETTY_VALUES PARALLEL "*")
endif()

# The configuration error contract of every process binary: exit 2 with file:line and key,
# before any DDS socket exists (observed with strace). Label "dds": it runs the DDS binaries.
if(IMP_BUILD_DDS)
  imp_add_system_test(config_errors_test SOURCES config_errors_test.cc LIBS Imp::sim
    DEPENDS imp_rogue imp_bridge imp_record imp_replay imp_wake_probe imp_reproduce
    DISCOVER LABEL dds TIMEOUT 120 PARALLEL "*")
endif()

# Hostile files (issue 18): every reader of recordings and configurations refuses a directory,
# /dev/zero, a FIFO and a file beyond its size limit with exit 2, before any DDS entity exists.
if(IMP_BUILD_DDS)
  add_test(NAME hostile_files COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE_DIR:imp_run>
    -DCONFIG=${PROJECT_SOURCE_DIR}/deploy/config/paper_experiment.yaml
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hostile_files
    -P ${CMAKE_CURRENT_SOURCE_DIR}/hostile_files_test.cmake)
  set_tests_properties(hostile_files PROPERTIES LABELS unit TIMEOUT 300)
endif()

# deploy/'s typed model (Python unittest, no root, label "unit"): every validation rule on a small
# bad file, the constants from idl/contract.yaml, and the resolved plans of the shipped
# deployments unchanged (deploy_model/plans).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(test model plan)
  add_test(NAME deploy_${test}_test
           COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/deploy_model/${test}_test.py)
  set_tests_properties(deploy_${test}_test PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# Deployments on emulated hosts (network namespaces; needs root, else skipped), label "deploy".
# deploy_cleanup runs after them even when they fail and removes any emulated host left behind.
if(IMP_BUILD_DDS)
  # Namespaces impd-NAME of their own (deploy/hosts.sh IMP_NETNS_PREFIX), so that other suites
  # using emulated hosts at the same time neither collide with nor remove these.
  set(IMP_DEPLOY_ENV "IMP_NETNS_PREFIX=impd-")
  foreach(test deploy_test deploy_network_test)
    imp_add_system_test(${test} SOURCES ${test}.cc LIBS Imp::sim
      DEFINITIONS IMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" IMP_BUILD_DIR="${PROJECT_BINARY_DIR}"
      DEPENDS imp_reproduce imp_netft_emulator imp_udp_image_emulator imp_joint_device_udp_image
      DISCOVER LABEL deploy TIMEOUT 300 EXTRA NO_PRETTY_VALUES
        PROPERTIES FIXTURES_REQUIRED deploy_hosts ENVIRONMENT "${IMP_DEPLOY_ENV}")
  endforeach()
  add_test(NAME deploy_cleanup COMMAND sh -c
    "[ \"$(id -u)\" -ne 0 ] || ${PROJECT_SOURCE_DIR}/deploy/hosts.sh destroy --all")
  set_tests_properties(deploy_cleanup PROPERTIES LABELS deploy RUN_SERIAL TRUE
    FIXTURES_CLEANUP deploy_hosts ENVIRONMENT "${IMP_DEPLOY_ENV}")
endif()

# Recordings replayed into a fresh controller and turned into the report (label "system").
if(IMP_BUILD_DDS)
  imp_add_system_test(replay_report_test
    SOURCES replay_report_test.cc ${PROJECT_SOURCE_DIR}/tools/run/child_process.cc
    INCLUDES ${PROJECT_SOURCE_DIR}/tools LIBS Imp::core Imp::json
    DEPENDS imp_record imp_replay imp_report)
  # One ctest test for the whole binary: its tests share one recording (SetUpTestSuite).
  add_test(NAME replay_report COMMAND replay_report_test)
  set_tests_properties(replay_report PROPERTIES LABELS system TIMEOUT 600)
  # imp_report on a 2 s wall-clock recording (plant on Cyclone): every figure drawn, the
  # provenance the run's, the recording read by @mcap/core (tests/report_system_test.py).
  add_test(NAME report_wall
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_system_test.py
                   --bin $<TARGET_FILE_DIR:imp_run> --interop ${CMAKE_CURRENT_SOURCE_DIR}/mcap_interop
                   --node ${IMP_NODE} --domain 92)
  set_tests_properties(report_wall PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 300)
endif()

# imp_bridge's forwarding between vendors (two DDS domains per test, 153..156), label "dds".
if(IMP_BUILD_DDS)
  add_executable(bridge_test bridge_test.cc
                 ${PROJECT_SOURCE_DIR}/components/transport/tests/test_support.cc)
  target_include_directories(bridge_test PRIVATE ${PROJECT_SOURCE_DIR}/components/transport/tests)
  target_link_libraries(bridge_test PRIVATE imp_bridge_lib GTest::gtest GTest::gtest_main
                        Imp::warnings)
  gtest_discover_tests(bridge_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS dds RUN_SERIAL TRUE
    TIMEOUT 60)
endif()

# The command line every program shares (Imp::cli): each executable defined outside a tests folder
# answers --version with "NAME VERSION (git COMMIT)" and exit 0, --help with exit 0, and an
# unknown option with the one usage-error wording and exit 2. The programs are found among the
# build's targets (imp_collect_programs), so a new one is checked without being listed here.
set(IMP_PROGRAMS)
imp_collect_programs(${PROJECT_SOURCE_DIR} IMP_PROGRAMS)
set(IMP_PROGRAM_FILES)
foreach(program ${IMP_PROGRAMS})
  list(APPEND IMP_PROGRAM_FILES "$<TARGET_FILE:${program}>")
endforeach()
list(JOIN IMP_PROGRAM_FILES "," IMP_PROGRAM_FILES)
add_test(NAME programs_cli COMMAND ${CMAKE_COMMAND} -DPROGRAMS=${IMP_PROGRAM_FILES}
  -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/programs_cli_test.cmake)
set_tests_properties(programs_cli PROPERTIES LABELS unit TIMEOUT 300)

# The installed and packaged tree works with the sources hidden (tests/install, docs/install.md).
if(IMP_BUILD_DDS)
  add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
           ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install PROPERTIES LABELS system TIMEOUT 600)
endif()
