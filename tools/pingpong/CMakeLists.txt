# imp_dds_pingpong: the middleware's own round trip on each vendor's API (docs/qos.md).
add_executable(imp_dds_pingpong pingpong_main.cc fastdds_link.cc cyclone_link.cc)
target_include_directories(imp_dds_pingpong PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imp_dds_pingpong PRIVATE Imp::idl_fastdds Imp::idl_cyclone Imp::runtime
                      Imp::json Imp::warnings)
