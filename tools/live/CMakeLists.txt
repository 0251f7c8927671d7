# imp_live (docs/live.md): the Foxglove WebSocket server and web page of a running system.
# imp_live_protocol: the client-message side without sockets or DDS (RFC 6455 frames, the HTTP
# upgrade request, the foxglove.websocket.v1 ops), unit-tested and fuzzed (tests/fuzz).
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(imp_live_protocol STATIC ws_codec.cc http_request.cc foxglove_protocol.cc)
target_include_directories(imp_live_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imp_live_protocol PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE OpenSSL::Crypto Imp::warnings)

if(IMP_BUILD_DDS)
  find_package(Threads REQUIRED)
  add_library(imp_live_lib STATIC live_server.cc dds_feed.cc)
  target_link_libraries(imp_live_lib PUBLIC imp_live_protocol imp_record_lib Imp::runtime
                        Threads::Threads PRIVATE Imp::warnings)
  add_executable(imp_live live_main.cc)
  target_link_libraries(imp_live PRIVATE imp_live_lib Imp::sim Imp::warnings)
endif()
