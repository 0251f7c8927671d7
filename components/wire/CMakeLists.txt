# Imp::wire — the contract's messages to and from the core's signal types, the table of topics and
# the checks on incoming messages that no process step owns. No DDS (the fuzzers build it alone).
add_library(imp_wire_lib STATIC convert.cc inbound.cc topic_table.cc)
add_library(Imp::wire ALIAS imp_wire_lib)
target_include_directories(imp_wire_lib PUBLIC ${PROJECT_SOURCE_DIR}/components
                                               ${PROJECT_SOURCE_DIR}/components/transport/include)
target_link_libraries(imp_wire_lib PUBLIC Imp::core PRIVATE Imp::warnings)
