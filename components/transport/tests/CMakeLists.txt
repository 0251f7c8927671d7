# Transport tests: every vendor pair in one process, each test on its own DDS domain (100+).

find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(imp_transport_tests
  config_test.cc
  test_support.cc
  deadline_test.cc
  roundtrip_test.cc
  interface_test.cc
  cdr_test.cc
  fastdds_payload_test.cc
  liveliness_test.cc
  origin_test.cc
  participant_id_test.cc
  linger_test.cc
  security_listener_test.cc)
target_link_libraries(imp_transport_tests PRIVATE Imp::transport Imp::warnings GTest::gtest_main
  imp_idl_cyclone imp_idl_fastdds)
# liveliness_test kills writers in processes of their own.
add_executable(lively_writer lively_writer.cc)
target_link_libraries(lively_writer PRIVATE Imp::transport Imp::warnings)
# linger_test stops a reader in a process of its own.
add_executable(stopped_reader stopped_reader.cc)
target_link_libraries(stopped_reader PRIVATE Imp::transport Imp::warnings)
add_dependencies(imp_transport_tests lively_writer stopped_reader)
target_compile_definitions(imp_transport_tests PRIVATE
  IMP_LIVELY_WRITER="$<TARGET_FILE:lively_writer>"
  IMP_STOPPED_READER="$<TARGET_FILE:stopped_reader>")
# cdr_test compares with Cyclone's own serialisation through the backend's conversions.
target_include_directories(imp_transport_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The Fast DDS backend's process exit (its own binary: it interposes nanosleep).
add_executable(imp_fastdds_exit_test fastdds_exit_test.cc)
target_link_libraries(imp_fastdds_exit_test PRIVATE Imp::transport Imp::warnings GTest::gtest_main
  imp_idl_fastdds ${CMAKE_DL_LIBS})
gtest_discover_tests(imp_fastdds_exit_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60 LABELS dds)
# Tests talk over UDP on loopback only; distinct domain ids let them run in parallel.
gtest_discover_tests(imp_transport_tests
  NO_PRETTY_VALUES
  DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 60 LABELS dds RUN_SERIAL TRUE)
