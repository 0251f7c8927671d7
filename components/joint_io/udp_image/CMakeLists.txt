# Imp::udp_image — the UDP process image of docs/hardware.md: its codec (no sockets) and the
# joint device plug-in for a box speaking it, libimp_joint_device_udp_image.so (C ABI of
# joint_io/joint_device_abi.h), put beside imp_joint_io where a plug-in NAME is looked for.
add_library(imp_udp_image_lib STATIC process_image.cc sequence_window.cc)
add_library(Imp::udp_image ALIAS imp_udp_image_lib)
target_include_directories(imp_udp_image_lib PUBLIC ${PROJECT_SOURCE_DIR}/components)
set_target_properties(imp_udp_image_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(imp_udp_image_lib PRIVATE Imp::warnings)

add_library(imp_joint_device_udp_image MODULE udp_image_device.cc)
target_link_libraries(imp_joint_device_udp_image PRIVATE imp_udp_image_lib
                      Imp::warnings)
set_target_properties(imp_joint_device_udp_image PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
