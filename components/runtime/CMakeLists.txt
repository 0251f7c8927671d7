# Imp::runtime — the process shell every process shares: command line, QoS file, logs, signals,
# clocks, readiness and diagnostics over the vendor-neutral transport. Without DDS only its
# DDS-free part (command-line values, logs, clocks, CPUs, signals) is built, for the fuzzers and
# the sanitizer build of the unit tests.
find_package(spdlog REQUIRED)
add_library(imp_runtime_lib STATIC
  cli.cc
  cpu_idle_poll.cc
  cpus.cc
  latency_stats.cc
  log.cc
  miss_attribution.cc
  miss_timeline.cc
  periodic_clock.cc
  realtime.cc
  stall_probe.cc
  stop_signal.cc)
add_library(Imp::runtime ALIAS imp_runtime_lib)
target_include_directories(imp_runtime_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_runtime_lib PUBLIC Imp::wire Imp::cli Threads::Threads
                      PRIVATE spdlog::spdlog Imp::warnings)
if(IMP_BUILD_DDS)
  target_sources(imp_runtime_lib PRIVATE
    component.cc
    process.cc)
  target_link_libraries(imp_runtime_lib PUBLIC Imp::transport)
endif()
