# Vendor-neutral DDS transport (Imp::transport) with Fast DDS 2.9 and Cyclone DDS 0.10 backends.
# Needs the targets of idl/ (imp_idl_fastdds, imp_idl_cyclone), Imp::contract and Imp::warnings.

add_library(imp_transport STATIC
  src/common.cc
  src/type_names.cc
  src/factory.cc
  src/vendor.cc
  fastdds/cdr.cc
  fastdds/convert.cc
  fastdds/core.cc
  fastdds/listeners.cc
  fastdds/participant.cc
  fastdds/participant_id.cc
  fastdds/qos.cc
  cyclone/config.cc
  cyclone/convert.cc
  cyclone/core.cc
  cyclone/domain.cc
  cyclone/listeners.cc
  cyclone/participant.cc)
target_include_directories(imp_transport PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The IDL text, embedded for MCAP schemas (ImpedanceIdl() in cdr.h); re-read when it changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/impedance.idl)
file(READ ${PROJECT_SOURCE_DIR}/idl/impedance.idl IMP_IDL_TEXT)
configure_file(src/impedance_idl_text.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/impedance_idl_text.h @ONLY)
target_include_directories(imp_transport PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(imp_transport
  PUBLIC Imp::contract PRIVATE imp_idl_fastdds imp_idl_cyclone Imp::warnings)
target_compile_features(imp_transport PUBLIC cxx_std_17)
add_library(Imp::transport ALIAS imp_transport)

if(IMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
