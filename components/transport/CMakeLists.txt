# Vendor-neutral DDS transport (Imp::transport) with Fast DDS 2.9 and Cyclone DDS 0.10 backends.
# Needs the targets of idl/ (imp_idl_fastdds, imp_idl_cyclone) and Imp::warnings.

add_library(imp_transport STATIC
  src/common.cpp
  src/factory.cpp
  src/vendor.cpp
  fastdds/convert.cpp
  fastdds/core.cpp
  fastdds/listeners.cpp
  fastdds/participant.cpp
  fastdds/qos.cpp
  cyclone/config.cpp
  cyclone/convert.cpp
  cyclone/core.cpp
  cyclone/domain.cpp
  cyclone/listeners.cpp
  cyclone/participant.cpp)
target_include_directories(imp_transport PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(imp_transport
  PRIVATE imp_idl_fastdds imp_idl_cyclone Imp::warnings)
target_compile_features(imp_transport PUBLIC cxx_std_17)
add_library(Imp::transport ALIAS imp_transport)

if(IMP_BUILD_TESTS OR BUILD_TESTING)
  add_subdirectory(tests)
endif()
