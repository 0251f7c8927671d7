# Vendor-neutral DDS transport (Imp::transport) with Fast DDS 2.9 and Cyclone DDS 0.10 backends.
# Needs the targets of idl/ (imp_idl_fastdds, imp_idl_cyclone), Imp::contract and Imp::warnings.
# The per-message converters of both backends are generated with the contract
# (components/contract, idl/generate.py) and compiled here.

add_library(imp_transport STATIC
  src/common.cc
  src/status.cc
  src/factory.cc
  src/refusals.cc
  src/security.cc
  src/vendor.cc
  fastdds/cdr.cc
  fastdds/core.cc
  fastdds/listeners.cc
  fastdds/participant.cc
  fastdds/participant_id.cc
  fastdds/qos.cc
  fastdds/recorded_cdr.cc
  ${IMP_FASTDDS_CONVERT_CC}
  cyclone/config.cc
  cyclone/core.cc
  cyclone/domain.cc
  cyclone/listeners.cc
  cyclone/participant.cc
  ${IMP_CYCLONE_CONVERT_CC})
set_source_files_properties(${IMP_FASTDDS_CONVERT_CC} ${IMP_CYCLONE_CONVERT_CC}
                            PROPERTIES GENERATED TRUE)
add_dependencies(imp_transport imp_contract_generate)
target_include_directories(imp_transport PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The generated converters include "fastdds/convert.h", "cyclone/convert.h" and "src/common.h".
target_include_directories(imp_transport PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imp_transport
  PUBLIC Imp::contract PRIVATE imp_idl_fastdds imp_idl_cyclone Imp::warnings)
target_compile_features(imp_transport PUBLIC cxx_std_17)
# DDS Security: libcrypto checks the identity's files; Cyclone loads its plugins by path.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(imp_transport PRIVATE OpenSSL::Crypto)
set(IMP_CYCLONE_PLUGIN_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian" CACHE PATH
    "folder of Cyclone DDS's libdds_security_{auth,ac,crypto}.so")
target_compile_definitions(imp_transport PRIVATE
  IMP_CYCLONE_PLUGIN_DIR="${IMP_CYCLONE_PLUGIN_DIR}")
add_library(Imp::transport ALIAS imp_transport)

if(IMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
