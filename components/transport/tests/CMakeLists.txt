# Transport tests: every vendor pair in one process, each test on its own DDS domain (100+).

find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(imp_transport_tests
  config_test.cpp
  test_support.cpp
  deadline_test.cpp
  roundtrip_test.cpp)
target_link_libraries(imp_transport_tests PRIVATE Imp::transport Imp::warnings GTest::gtest_main)
# Tests talk over UDP on loopback only; distinct domain ids let them run in parallel.
gtest_discover_tests(imp_transport_tests
  DISCOVERY_TIMEOUT 30
  PROPERTIES TIMEOUT 60 LABELS "dds;transport")
