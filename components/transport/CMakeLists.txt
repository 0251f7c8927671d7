# Vendor-neutral DDS transport (Imp::transport) with Fast DDS 2.9 and Cyclone DDS 0.10 backends.
# Needs the targets of idl/ (imp_idl_fastdds, imp_idl_cyclone) and Imp::warnings.

add_library(imp_transport STATIC
  src/common.cc
  src/factory.cc
  src/vendor.cc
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
target_link_libraries(imp_transport
  PRIVATE imp_idl_fastdds imp_idl_cyclone Imp::warnings)
target_compile_features(imp_transport PUBLIC cxx_std_17)
add_library(Imp::transport ALIAS imp_transport)

if(IMP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
