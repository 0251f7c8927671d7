# imp_design: the design tool (Theorem 3.1) — check a potential and its gains over the system.
add_library(imp_design_lib STATIC system_design_check.cc design_table.cc study.cc study_runner.cc
  study_output.cc paired_stats.cc progress_bar.cc run_files.cc)
target_include_directories(imp_design_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imp_design_lib PUBLIC Imp::sim Imp::json Imp::cli Threads::Threads
  PRIVATE Imp::warnings)
add_executable(imp_design design_main.cc)
target_link_libraries(imp_design PRIVATE imp_design_lib Imp::cli Imp::warnings)
