# The system's contract: the message value types (imp::msg), the topics, QoS classes, modes,
# commands and component names (imp::contract), the QoS file loader and the IDL text. Depends
# on the core only; no DDS.
#
# Generated at build time by idl/generate.py from idl/impedance.idl and idl/contract.yaml, into
# this directory's binary dir (never committed): messages.h, topics.h, the IDL text, and both
# vendors' converters (compiled into Imp::transport, see components/transport).

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(IMP_IDL_FILE ${PROJECT_SOURCE_DIR}/idl/impedance.idl)
set(IMP_CONTRACT_YAML ${PROJECT_SOURCE_DIR}/idl/contract.yaml)
set(IMP_GENERATOR ${PROJECT_SOURCE_DIR}/idl/generate.py)
set(IMP_CONTRACT_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(IMP_CONTRACT_GEN_HEADERS
  ${IMP_CONTRACT_GEN_DIR}/include/imp/contract/messages.h
  ${IMP_CONTRACT_GEN_DIR}/include/imp/contract/topics.h)
# Both vendors' converters, for components/transport.
set(IMP_FASTDDS_CONVERT_CC ${IMP_CONTRACT_GEN_DIR}/transport/fastdds_convert.cc
    CACHE INTERNAL "generated Fast DDS converters")
set(IMP_CYCLONE_CONVERT_CC ${IMP_CONTRACT_GEN_DIR}/transport/cyclone_convert.cc
    CACHE INTERNAL "generated Cyclone DDS converters")
add_custom_command(
  OUTPUT ${IMP_CONTRACT_GEN_HEADERS} ${IMP_CONTRACT_GEN_DIR}/src/idl_text.cc
         ${IMP_FASTDDS_CONVERT_CC} ${IMP_CYCLONE_CONVERT_CC}
  COMMAND Python3::Interpreter ${IMP_GENERATOR} --idl ${IMP_IDL_FILE}
          --contract ${IMP_CONTRACT_YAML} --out ${IMP_CONTRACT_GEN_DIR}
  DEPENDS ${IMP_GENERATOR} ${IMP_IDL_FILE} ${IMP_CONTRACT_YAML}
  COMMENT "generate.py: contract code from impedance.idl and contract.yaml"
  VERBATIM)
add_custom_target(imp_contract_generate DEPENDS ${IMP_CONTRACT_GEN_HEADERS}
  ${IMP_FASTDDS_CONVERT_CC} ${IMP_CYCLONE_CONVERT_CC})

add_library(imp_contract
  src/qos_profile.cc
  src/topic_table.cc
  ${IMP_CONTRACT_GEN_DIR}/src/idl_text.cc
  ${IMP_CONTRACT_GEN_HEADERS}
)
add_library(Imp::contract ALIAS imp_contract)
add_dependencies(imp_contract imp_contract_generate)
set_target_properties(imp_contract PROPERTIES EXPORT_NAME contract)  # Imp::contract once installed
target_include_directories(imp_contract PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<BUILD_INTERFACE:${IMP_CONTRACT_GEN_DIR}/include>
                                               $<INSTALL_INTERFACE:include>)
target_link_libraries(imp_contract PUBLIC Imp::core PRIVATE $<BUILD_INTERFACE:Imp::warnings>)

if(IMP_BUILD_TESTS)
  # The generator's errors on unsupported IDL (tests/idl).
  add_test(NAME IdlGenerator.RejectsUnsupportedIdlWithFileAndLine
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/idl/check_generator.py
                   ${IMP_GENERATOR} ${IMP_IDL_FILE} ${IMP_CONTRACT_YAML})
  set_tests_properties(IdlGenerator.RejectsUnsupportedIdlWithFileAndLine PROPERTIES LABELS unit)
endif()
