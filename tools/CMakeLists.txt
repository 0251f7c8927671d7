# The main job of the distributed system: launches the processes, scores the run.
if(IMP_BUILD_DDS)
  add_executable(imp_run run/run_main.cc run/child_process.cc)
  target_include_directories(imp_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_run PRIVATE Imp::runtime Imp::warnings)
endif()

if(IMP_BUILD_DDS)
  add_executable(imp_rogue rogue/rogue_main.cc)
  target_link_libraries(imp_rogue PRIVATE Imp::runtime Imp::warnings)
endif()

# MCAP recording library (no DDS) and its command-line tool.
add_subdirectory(mcap)

# imp_record: the DDS recorder (needs the transport and the process shell).
if(IMP_BUILD_DDS)
  add_library(imp_record_lib STATIC record/recorder.cc record/loss_counter.cc
                                    record/topic_filter.cc)
  target_include_directories(imp_record_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(imp_record_lib PUBLIC Imp::runtime Imp::mcap PRIVATE Imp::warnings)
  add_executable(imp_record record/record_main.cc)
  target_link_libraries(imp_record PRIVATE imp_record_lib Imp::warnings)
endif()
