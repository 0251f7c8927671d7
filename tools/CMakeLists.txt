if(IMP_BUILD_DDS)
  # Scoring from the ControllerState stream, shared by imp_run and imp_report.
  add_library(imp_score STATIC score/state_score.cc)
  add_library(Imp::score ALIAS imp_score)
  target_include_directories(imp_score PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_score PUBLIC Imp::runtime Imp::sim PRIVATE Imp::warnings)
endif()

if(IMP_BUILD_DDS)
  # The platform's wake-up latency (the floor under any deadline; docs/qos.md).
  add_executable(imp_wake_probe probe/wake_probe_main.cc)
  target_link_libraries(imp_wake_probe PRIVATE Imp::runtime Imp::json Imp::warnings)
  # A host pause on demand (SCHED_FIFO busy threads on every CPU): the stall-recovery tests.
  add_executable(imp_host_stall probe/host_stall_main.cc)
  target_link_libraries(imp_host_stall PRIVATE Imp::runtime Imp::json Imp::warnings)

  # Fault injection: bad JointCommands, and the JSON line of what joint_io made of them.
  add_library(imp_rogue_lib STATIC rogue/rogue_report.cc)
  target_include_directories(imp_rogue_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_rogue_lib PUBLIC Imp::wire Imp::json PRIVATE Imp::warnings)
  add_executable(imp_rogue rogue/rogue_main.cc)
  target_link_libraries(imp_rogue PRIVATE imp_rogue_lib Imp::runtime Imp::warnings)
endif()

# MCAP recording library (no DDS) and its command-line tool.
add_subdirectory(mcap)

# The emulated ATI Net F/T box (its logic without DDS; the process with DDS).
add_subdirectory(netft_emulator)
# The emulated I/O box of the UDP process image (joint_io's udp_image plug-in).
add_subdirectory(udp_image_emulator)
# The design tool (no DDS): imp_design check.
add_subdirectory(design)

# imp_record: the DDS recorder (needs the transport and the process shell).
if(IMP_BUILD_DDS)
  # SHA-256 of the configuration and the date, for the provenance (imp_record, imp_report).
  find_package(OpenSSL REQUIRED COMPONENTS Crypto)
  add_library(imp_digest STATIC record/file_digest.cc)
  target_include_directories(imp_digest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_digest PUBLIC Imp::core PRIVATE OpenSSL::Crypto Imp::warnings)
  add_library(imp_record_lib STATIC record/recorder.cc record/loss_counter.cc
                                    record/topic_filter.cc record/recording_gaps.cc
                                    record/ready_file.cc)
  target_include_directories(imp_record_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_record_lib PUBLIC Imp::runtime Imp::mcap imp_digest
                        PRIVATE Imp::warnings)
  add_executable(imp_record record/record_main.cc)
  target_link_libraries(imp_record PRIVATE imp_record_lib Imp::warnings)

  # The main job: launches the processes, scores the run (and checks its recording). Its parts
  # (docs/architecture.md, "imp_run"): options, supervisor, monitor, fault plan, judge, report.
  find_package(nlohmann_json 3 REQUIRED)
  add_library(imp_run_lib STATIC
    run/child_process.cc run/run_options.cc run/system_launch.cc run/supervisor.cc
    run/system_monitor.cc run/fault_plan.cc run/fault_runner.cc run/fault_judge.cc
    run/run_json.cc run/miss_report.cc run/status_file.cc run/recording_check.cc run/study_runs.cc)
  target_include_directories(imp_run_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_run_lib PUBLIC Imp::runtime Imp::score Imp::cli imp_record_lib
                        imp_design_lib nlohmann_json::nlohmann_json PRIVATE Imp::warnings)
  add_executable(imp_run run/run_main.cc)
  target_link_libraries(imp_run PRIVATE imp_run_lib Imp::warnings)
endif()

# Figures and tables from recordings (needs the MCAP reader of tools/mcap).
if(IMP_BUILD_DDS)
  add_library(imp_report_lib STATIC report/recorded_runs.cc report/report_writer.cc)
  target_include_directories(imp_report_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_report_lib PUBLIC Imp::score Imp::mcap Imp::json imp_digest
                        PRIVATE Imp::warnings)
  add_executable(imp_report report/report_main.cc)
  target_link_libraries(imp_report PRIVATE imp_report_lib Imp::cli Imp::warnings)
endif()

# imp_replay: recordings back onto DDS (reuses the recorder's topic selection).
if(IMP_BUILD_DDS)
  add_executable(imp_replay replay/replay_main.cc replay/replayer.cc)
  target_include_directories(imp_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_replay PRIVATE imp_record_lib Imp::warnings)
endif()

# imp_bridge: every topic between two participants (Cyclone processes in a discovery-server
# deployment; docs/deploy.md).
if(IMP_BUILD_DDS)
  add_library(imp_bridge_lib STATIC bridge/vendor_bridge.cc)
  target_include_directories(imp_bridge_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_bridge_lib PUBLIC imp_record_lib PRIVATE Imp::warnings)
  add_executable(imp_bridge bridge/bridge_main.cc)
  target_link_libraries(imp_bridge PRIVATE imp_bridge_lib Imp::warnings)
endif()

# imp_live: the running system in Foxglove Studio and in a browser (uses the recorder's QoS and
# topic selection).
add_subdirectory(live)

# imp_dds_pingpong: each vendor's own round trip, the floor under the loop latency (benchmark).
if(IMP_BUILD_DDS)
  add_subdirectory(pingpong)
endif()
