# The system's contract: message value types (imp::msg), topic names and table, QoS classes,
# the QoS file loader, modes and commands (imp::contract). Depends on the core only; no DDS.
add_library(imp_contract
  src/qos_profile.cc
  src/topic_table.cc
  src/topics.cc
)
add_library(Imp::contract ALIAS imp_contract)
target_include_directories(imp_contract PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imp_contract PUBLIC Imp::core PRIVATE Imp::warnings)
