# imp_udp_image_emulator: an I/O box speaking the UDP process image (docs/hardware.md) whose
# encoders and amplifiers are the simulated plant's.
add_library(imp_image_box_lib STATIC image_box.cc image_faults.cc)
target_include_directories(imp_image_box_lib PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(imp_image_box_lib PUBLIC Imp::udp_image Imp::core imp_netft_box_lib
                      PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  add_executable(imp_udp_image_emulator udp_image_emulator_main.cc)
  target_link_libraries(imp_udp_image_emulator PRIVATE imp_image_box_lib Imp::joint_io
                        Imp::runtime Imp::warnings)
endif()
