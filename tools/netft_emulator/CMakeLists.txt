# imp_netft_emulator: an ATI Net F/T box over RDT serving the plant's simulated wrench.
add_library(imp_netft_box_lib STATIC netft_box.cc fault_options.cc udp_socket.cc)
target_include_directories(imp_netft_box_lib PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(imp_netft_box_lib PUBLIC Imp::force_sensor PRIVATE Imp::warnings)
if(IMP_BUILD_DDS)
  add_executable(imp_netft_emulator netft_emulator_main.cc)
  target_link_libraries(imp_netft_emulator PRIVATE imp_netft_box_lib Imp::runtime Imp::warnings)
endif()
