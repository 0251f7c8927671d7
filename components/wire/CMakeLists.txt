# Imp::wire — the contract's messages to and from the core's signal types and
# the checks on incoming messages that no process step owns. No DDS (the fuzzers build it alone).
add_library(imp_wire_lib STATIC convert.cc inbound.cc)
add_library(Imp::wire ALIAS imp_wire_lib)
target_include_directories(imp_wire_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
target_link_libraries(imp_wire_lib PUBLIC Imp::core Imp::contract PRIVATE Imp::warnings)
